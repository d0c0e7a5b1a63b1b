# Row 3: Mail / Outlook / Thunderbird.
#
# State the checkers and setups use (the simulated desktop implements it). The account is
# alex@example.com. Addresses are plain 'name@example.com' strings.
#   files                 attachments saved to disk, files to attach ('~/Documents/lease.pdf')
#   mail.inbox            received messages, wherever they are now: list of {from: str,
#                         to: [str], cc: [str], subject: str, body: str, attachments: [str]
#                         (file names), read: bool, flagged: bool (Thunderbird: starred),
#                         folder: str ('Inbox', a user folder / mailbox, the trash folder
#                         'Trash' or Outlook's 'Deleted Items', the junk folder 'Junk' or
#                         Outlook's 'Junk Email')}
#   mail.sent             messages sent: list of {to: [str], cc: [str], bcc: [str], subject: str,
#                         body: str, attachments: [str]}
#   mail.drafts           saved drafts, same fields as mail.sent
#   mail.folders          user folders (Mail: mailboxes): list of {name: str}
#   mail.rules            rules (Thunderbird: message filters) that move mail from a sender:
#                         list of {name: str, from: str, folder: str}
#   mail.signature        str, the default signature
app: mail

pools:
  mail_folders: [Receipts, Travel, Projects, Family, Clients, Newsletters]
  mail_signatures:
    - "Best regards, Alex Morgan"
    - "Cheers, Alex"
    - "Alex Morgan | Project Coordinator"
    - "Thanks, Alex (555) 010-4477"
    - "Kind regards, Alex Morgan, Contoso Ltd"
    - "Alex Morgan, sent from my desk"
  mail_trash:
    - {macos: Trash, windows: Deleted Items, linux: Trash}
  mail_junk:
    - {macos: Junk, windows: Junk Email, linux: Junk}
  mail_newsletters:
    - {subject: "Weekly deals: 40% off garden tools", from: deals@shop.example.com}
    - {subject: "You have won a free cruise", from: prizes@lucky.example.net}
    - {subject: "Your account needs verification", from: security@verify.example.net}
    - {subject: "Hot singles in your area", from: promo@meet.example.net}
    - {subject: "Claim your gift card now", from: rewards@bonus.example.net}
    - {subject: "Lose 10 pounds in a week", from: offers@slim.example.net}

templates:
  - id: compose_send
    revision: 2
    text:
      - 'Send an email to {person.name} at {person.email} with the subject "{subject}" and this text: "{sentence}"'
      - macos: 'Press Command-N in Mail, write to {person.email} with the subject "{subject}", type "{sentence}" as the message and send it.'
        windows: 'Start a new mail in Outlook to {person.email}, subject "{subject}", with "{sentence}" in the body, and send it.'
        linux: 'Click Write in Thunderbird, address it to {person.email}, use the subject "{subject}", type "{sentence}" and send it.'
      - 'Can you email {person.first} ({person.email}) for me? Subject: "{subject}". Message: "{sentence}"'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      sentence: {derive: mail.body}
    checker:
      kind: item
      collection: mail.sent
      where:
        to: {op: contains, value: "{person.email}"}
        subject: "{subject}"
        body: {op: contains, value: "{sentence}"}

  - id: send_with_cc
    revision: 2
    text:
      - 'Email {to.name} ({to.email}) with the subject "{subject}" and copy {cc.name} ({cc.email}) on it. The message can just say "{note}"'
      - 'Write to {to.email} about "{subject}" (use that as the subject), put {cc.email} in the Cc field, say "{note}" and send it.'
    slots:
      to: {pool: people}
      cc: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      note: {derive: mail.body}
    distinct: [[to, cc]]
    checker:
      kind: item
      collection: mail.sent
      where:
        to: {op: contains, value: "{to.email}"}
        cc: {op: contains, value: "{cc.email}"}
        subject: "{subject}"

  - id: save_draft
    revision: 2
    text:
      - 'Start an email to {person.email} with the subject "{subject}" and the text "{note}", but don''t send it yet: save it as a draft.'
      - 'I''m not ready to send this. Put together a draft to {person.name} ({person.email}) titled "{subject}" that says "{note}", and leave it in Drafts.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      note: {derive: mail.body}
    checker:
      kind: all
      checks:
        - kind: item
          collection: mail.drafts
          where: {to: {op: contains, value: "{person.email}"}, subject: "{subject}", body: {op: contains, value: "{note}"}}
        - {kind: item, collection: mail.sent, where: {subject: {op: contains, value: "{subject}"}}, present: false}

  - id: reply
    revision: 2
    text:
      - 'Reply to {person.name}''s email "{subject}" with "{reply}"'
      - macos: 'Select the message from {person.first} about "{subject}" in Mail, press Command-R and answer "{reply}", then send.'
        windows: 'Open {person.first}''s email "{subject}" in Outlook, click Reply, write "{reply}" and send it.'
        linux: 'Open {person.first}''s message "{subject}" in Thunderbird, click Reply, write "{reply}" and send it.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      reply: {derive: mail.reply}
      body: {derive: mail.body}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{body}", attachments: [], read: false, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.sent
      where:
        to: {op: contains, value: "{person.email}"}
        subject: {op: contains, value: "{subject}"}
        body: {op: contains, value: "{reply}"}

  - id: reply_all
    revision: 2
    text:
      - 'Use Reply All on "{subject}" from {sender.name} so that {other.first} gets the answer too. Write "{reply}"'
      - '{sender.first} sent "{subject}" to me and {other.name}. Answer everyone on that thread with "{reply}"'
    slots:
      sender: {pool: people}
      other: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      reply: {derive: mail.reply}
    distinct: [[sender, other]]
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{sender.email}", to: [alex@example.com, "{other.email}"], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: false, flagged: false, folder: Inbox}
    checker:
      kind: all
      checks:
        - kind: item
          collection: mail.sent
          where: {to: {op: contains, value: "{sender.email}"}, subject: {op: contains, value: "{subject}"}, body: {op: contains, value: "{reply}"}}
        - kind: any
          checks:
            - {kind: item, collection: mail.sent, where: {to: {op: contains, value: "{other.email}"}, subject: {op: contains, value: "{subject}"}}}
            - {kind: item, collection: mail.sent, where: {cc: {op: contains, value: "{other.email}"}, subject: {op: contains, value: "{subject}"}}}

  - id: forward
    revision: 2
    text:
      - 'Forward the email "{subject}" from {sender.name} to {to.name} at {to.email}.'
      - macos: 'In Mail, select "{subject}" from {sender.first}, press Shift-Command-F and send it on to {to.email}.'
        windows: 'In Outlook, open "{subject}" from {sender.first}, choose Forward and send it to {to.email}.'
        linux: 'In Thunderbird, select "{subject}" from {sender.first}, press Ctrl+L and forward it to {to.email}.'
    slots:
      sender: {pool: people}
      to: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
    distinct: [[sender, to]]
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{sender.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: true, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.sent
      where: {to: {op: contains, value: "{to.email}"}, subject: {op: contains, value: "{subject}"}}

  - id: send_attachment
    text:
      - 'Send {file} from my Documents folder to {person.email} as an attachment. Subject: "{person.first}, here is {file}".'
      - 'Email {person.name} ({person.email}) the file Documents/{file}, attached, with the subject "{person.first}, here is {file}".'
    slots:
      person: {pool: people}
      file: {pool: pdf_files}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "PDF placeholder for {file}"}
    checker:
      kind: item
      collection: mail.sent
      where:
        to: {op: contains, value: "{person.email}"}
        attachments: {op: contains, value: "{file}"}

  - id: save_attachment
    revision: 2
    text:
      - 'Save the attachment {file} from {person.name}''s email "{subject}" to the {folder} folder.'
      - '{person.first} mailed me {file} (subject "{subject}"). Save that attachment in my {folder} folder.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      file: {derive: mail.attachment}
      folder: {values: [Desktop, Documents, Downloads]}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: ["{file}"], read: false, flagged: false, folder: Inbox}
    checker: {kind: file_exists, path: "~/{folder}/{file}"}

  - id: flag_message
    revision: 2
    text:
      - macos: 'Flag the email "{subject}" from {person.name} in Mail so I remember to follow up.'
        windows: 'Flag the email "{subject}" from {person.name} in Outlook so I remember to follow up.'
        linux: 'Star the message "{subject}" from {person.name} in Thunderbird so I remember to follow up.'
      - macos: 'I need to come back to {person.first}''s message "{subject}". Mark it with a flag.'
        windows: 'I need to come back to {person.first}''s message "{subject}". Put a flag on it in Outlook.'
        linux: 'I need to come back to {person.first}''s message "{subject}". Give it a star in Thunderbird.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: true, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.inbox
      where: {subject: "{subject}", flagged: true}

  - id: mark_unread
    revision: 2
    text:
      - 'Mark the email "{subject}" from {person.name} as unread.'
      - 'I opened "{subject}" from {person.first} too early. Set it back to unread in {app} so I see it later.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: true, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.inbox
      where: {subject: "{subject}", read: false}

  - id: move_to_folder
    revision: 2
    text:
      - macos: 'Move the message "{subject}" from {person.name} out of the Inbox into the {folder} mailbox.'
        windows: 'Move the email "{subject}" from {person.name} out of the Inbox into the {folder} folder in Outlook.'
        linux: 'Move the message "{subject}" from {person.name} out of the Inbox into the {folder} folder in Thunderbird.'
      - 'File {person.first}''s email "{subject}" under {folder} in {app}.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      folder: {derive: mail.folder}
    setup:
      - {op: item, collection: mail.folders, value: {name: "{folder}"}}
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: true, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.inbox
      where: {subject: "{subject}", folder: "{folder}"}

  - id: create_folder
    text:
      - macos: 'Create a new mailbox called "{folder}" in Mail (Mailbox > New Mailbox).'
        windows: 'Create a new folder named "{folder}" under the Inbox in Outlook.'
        linux: 'Make a new folder called "{folder}" in Thunderbird.'
      - 'Add a folder named "{folder}" to {app}; I want to start sorting mail into it.'
    slots:
      folder: {pool: mail_folders}
    checker:
      kind: item
      collection: mail.folders
      where: {name: "{folder}"}

  - id: delete_message
    revision: 2
    text:
      - 'Delete the email "{subject}" from {person.name}.'
      - 'Get rid of {person.first}''s message "{subject}" in {app}; it can go to the {trash} folder.'
    slots:
      person: {pool: people}
      mail: {pool: mails}
      subject: {derive: mail.subject}
      trash: {pool: mail_trash, hidden: true}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "{subject}", body: "{mail.body}", attachments: [], read: true, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.inbox
      where: {subject: "{subject}", folder: "{trash}"}

  - id: mark_junk
    text:
      - macos: 'The message "{spam.subject}" from {spam.from} is spam. Move it to Junk in Mail.'
        windows: 'The email "{spam.subject}" from {spam.from} is spam. Report it as junk in Outlook.'
        linux: 'The message "{spam.subject}" from {spam.from} is spam. Mark it as junk in Thunderbird.'
      - 'Mark "{spam.subject}" as junk mail in {app} so it ends up in the {junk} folder.'
    slots:
      spam: {pool: mail_newsletters}
      junk: {pool: mail_junk, hidden: true}
    setup:
      - op: item
        collection: mail.inbox
        value: {from: "{spam.from}", to: [alex@example.com], cc: [], subject: "{spam.subject}", body: "Click here now.", attachments: [], read: false, flagged: false, folder: Inbox}
    checker:
      kind: item
      collection: mail.inbox
      where: {subject: "{spam.subject}", folder: "{junk}"}

  - id: rule_move_from_sender
    text:
      - macos: 'Add a rule in Mail > Settings > Rules that moves every new message from {person.email} to the {folder} mailbox.'
        windows: 'Create an Outlook rule that moves all mail from {person.email} into the {folder} folder.'
        linux: 'Set up a Thunderbird message filter (Tools > Message Filters) that moves mail from {person.email} to the {folder} folder.'
      - 'From now on, anything {person.name} ({person.email}) sends me should go straight to {folder}. Set up a rule for that in {app}.'
    slots:
      person: {pool: people}
      folder: {pool: mail_folders}
    setup:
      - {op: item, collection: mail.folders, value: {name: "{folder}"}}
    checker:
      kind: item
      collection: mail.rules
      where: {from: {op: contains, value: "{person.email}"}, folder: "{folder}"}

  - id: signature
    text:
      - macos: 'Create a signature in Mail > Settings > Signatures that reads "{sig}" and use it for new messages.'
        windows: 'In Outlook''s signature settings, add a signature that reads "{sig}" and make it the default for new messages.'
        linux: 'Put "{sig}" in the Signature text box of the Thunderbird account settings.'
      - 'I want every new email from {app} to end with "{sig}". Set that up as my signature.'
    slots:
      sig: {pool: mail_signatures}
    setup:
      - {op: state, path: mail.signature, value: ""}
    checker: {kind: state, path: mail.signature, op: contains, value: "{sig}"}

  - id: mark_folder_read
    text:
      - macos: 'Mark every message in the {folder} mailbox as read.'
        windows: 'Mark all the emails in the {folder} folder as read in Outlook.'
        linux: 'Use Mark Folder Read in Thunderbird on the {folder} folder.'
      - 'The {folder} folder in {app} is full of unread mail I don''t need to open. Mark all of it as read.'
    slots:
      folder: {pool: mail_folders}
    setup:
      - {op: item, collection: mail.folders, value: {name: "{folder}"}}
      - {op: item, collection: mail.inbox, value: {from: news@updates.example.com, to: [alex@example.com], cc: [], subject: "March update", body: "News.", attachments: [], read: false, flagged: false, folder: "{folder}"}}
      - {op: item, collection: mail.inbox, value: {from: news@updates.example.com, to: [alex@example.com], cc: [], subject: "April update", body: "News.", attachments: [], read: false, flagged: false, folder: "{folder}"}}
      - {op: item, collection: mail.inbox, value: {from: news@updates.example.com, to: [alex@example.com], cc: [], subject: "May update", body: "News.", attachments: [], read: false, flagged: false, folder: "{folder}"}}
    checker:
      kind: item
      collection: mail.inbox
      where: {folder: "{folder}", read: false}
      present: false

  - id: move_all_from_sender
    text:
      - 'Move every email from {person.name} ({person.email}) in my Inbox to the {folder} folder. Leave other people''s mail where it is.'
      - 'Search {app} for messages from {person.email} and put all of them in {folder}.'
    slots:
      person: {pool: people}
      other: {pool: people, hidden: true}
      folder: {pool: mail_folders}
    distinct: [[person, other]]
    setup:
      - {op: item, collection: mail.folders, value: {name: "{folder}"}}
      - {op: item, collection: mail.inbox, value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "First draft", body: "Here is a first draft.", attachments: [], read: true, flagged: false, folder: Inbox}}
      - {op: item, collection: mail.inbox, value: {from: "{person.email}", to: [alex@example.com], cc: [], subject: "Second draft", body: "Here is the revision.", attachments: [], read: true, flagged: false, folder: Inbox}}
      - {op: item, collection: mail.inbox, value: {from: "{other.email}", to: [alex@example.com], cc: [], subject: "Lunch?", body: "Are you free?", attachments: [], read: true, flagged: false, folder: Inbox}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: mail.inbox, where: {from: "{person.email}", folder: "{folder}"}, count: 2}
        - {kind: item, collection: mail.inbox, where: {from: "{other.email}", folder: Inbox}}
