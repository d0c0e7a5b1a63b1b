# Row 6: Notes / OneNote / Gnote.
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                 text files a task reads, and exported notes ('~/Desktop/Gift Ideas.pdf')
#   notes.notes           list of notes: {title: str (the first line in Notes and Gnote, the
#                         page title in OneNote), body: str (the text below the title),
#                         folder: str (the Notes folder, the OneNote section, the Gnote
#                         notebook; 'Notes', 'Quick Notes' and 'Unfiled Notes' by default),
#                         pinned: bool, locked: bool}. Deleted notes leave the list (the
#                         Recently Deleted folder and OneNote's Deleted Pages are not in it).
#   notes.folders         list of folders / sections / notebooks: {name: str}
#
# OneNote has no pinned pages and Gnote no locked notes, so no template asks to pin or
# lock; `pinned` and `locked` are listed to complete the note's shape.
app: notes

pools:
  folder_names: [Work, Personal, Recipes, Travel, School, Projects, Journal, Home]
  notebook_names: [Book Club, Garden Ideas, House Hunting, Wedding, Side Business, Fitness Log, Lisbon Trip, Taxes 2027]
  note_renames:  # each with the text of the note it renames
    - {old: Ideas, new: App Ideas 2027, body: A budgeting app that reads receipts.}
    - {old: Trip, new: Lisbon Trip Plan, body: Three days in Lisbon and a day in Sintra.}
    - {old: List, new: Hardware Store List, body: "Screws, wood glue and a new drill bit."}
    - {old: Meeting, new: Staff Meeting Notes, body: The staff meeting moves to Tuesdays at 10.}
    - {old: Recipes, new: Weeknight Dinners, body: Tacos on Monday and stir-fry on Wednesday.}
    - {old: Books, new: Books for the Summer, body: Two novels and a travel memoir for the beach.}
    - {old: New Note, new: Wi-Fi Setup Steps, body: Restart the router and then join HomeNet-5G.}
  folder_renames:  # each with a note that fits the folder
    - {old: Misc, new: Archive, title: Old Passwords Hint, body: The hint is the name of our first dog.}
    - {old: Work, new: Work 2027, title: Team Offsite, body: The offsite is in Denver in the second week of May.}
    - {old: Stuff, new: Household, title: Cleaning Rota, body: Kitchen on Mondays and bathrooms on Thursdays.}
    - {old: Trip, new: Japan Trip, title: Tokyo Hotels, body: Two nights in Shinjuku and two in Asakusa.}
    - {old: School, new: Evening Classes, title: Spanish Class, body: Homework is due every Wednesday evening.}
    - {old: Health, new: Doctor Visits, title: Checkup Questions, body: Ask about the allergy test results.}
  note_lists:  # a list note: a heading and three items that belong under it
    - {heading: Packing List, items: [passport, charger, sunglasses]}
    - {heading: Baking Supplies, items: [flour, butter, sugar]}
    - {heading: Camping Gear, items: [tent, sleeping bag, flashlight]}
    - {heading: Mailing Supplies, items: [stamps, envelopes, tape]}
    - {heading: Beach Bag, items: [sunscreen, towel, water bottle]}
    - {heading: Hardware Store, items: [batteries, light bulbs, fuses]}
    - {heading: Picnic Basket, items: [sandwiches, lemonade, blanket]}
    - {heading: School Bag, items: [notebook, pens, calculator]}
  tagged_notes:  # a note found by one word in its text, and the folder it belongs in
    - {word: warranty, title: Dishwasher, body: The warranty on the dishwasher runs until March 2028., folder: Home}
    - {word: invoice, title: Freelance Work, body: Send the invoice for the logo design by Friday., folder: Work}
    - {word: prototype, title: App Sketches, body: Show the prototype to the design team on Monday., folder: Projects}
    - {word: receipt, title: New Laptop, body: Keep the receipt for the laptop in case it needs repairs., folder: Home}
    - {word: contract, title: Apartment, body: The rental contract ends on June 30., folder: Personal}
    - {word: vacation, title: Summer Break, body: Take the vacation days before the end of the year., folder: Travel}
    - {word: syllabus, title: Biology Course, body: The syllabus lists three quizzes and a final exam., folder: School}
    - {word: oregano, title: Pizza Night, body: Add fresh oregano after the pizza comes out of the oven., folder: Recipes}
  folder_pairs:  # a folder and the two notes filed in it
    - {folder: Work, first: {title: Meeting Notes, body: We decided to move the launch to May.}, second: {title: Q3 Priorities, body: Hire two engineers and ship the mobile app.}}
    - {folder: Personal, first: {title: Reading List, body: "Piranesi, The Overstory and Educated."}, second: {title: Gift Ideas, body: A scarf for Mom and a puzzle for Sam.}}
    - {folder: Recipes, first: {title: Recipes to Try, body: "Lentil soup, mushroom risotto and banana bread."}, second: {title: Family Recipes, body: Grandma's apple pie uses six green apples.}}
    - {folder: Travel, first: {title: Packing List, body: "Passport, charger and sunglasses."}, second: {title: Trip Budget, body: "Flights 420, hotel 380, food about 200."}}
    - {folder: School, first: {title: Lecture Notes, body: Photosynthesis turns light into chemical energy.}, second: {title: Exam Schedule, body: Biology on Monday and history on Wednesday.}}
    - {folder: Projects, first: {title: Project Ideas, body: A shared calendar for the whole team.}, second: {title: Launch Checklist, body: Test the sign-up form and update the press page.}}
    - {folder: Journal, first: {title: Morning Pages, body: Slept well and went for a long walk.}, second: {title: Travel Journal, body: Day one in the old town and we loved it.}}
    - {folder: Home, first: {title: Grocery List, body: "Milk, eggs, bread and coffee beans."}, second: {title: Home Repairs, body: Fix the leaky faucet in the kitchen.}}
  agenda_topics: [the Q3 budget, the hiring plan, the launch checklist, onboarding feedback, the travel policy, the product roadmap]

templates:
  - id: new_note
    revision: 2
    text:
      - macos: 'Create a new {thing} in Notes titled "{title}" with the line "{sentence}" under the title.'
        windows: 'Add a new {thing} in OneNote titled "{title}" and type this under the title: {sentence}'
        linux: 'Create a new {thing} in Gnote titled "{title}" with the line "{sentence}" under the title.'
      - 'Jot this down as a new {thing} in {app} under the title "{title}": "{sentence}"'
      - 'I need a {thing} called "{title}" in {app}. Its text should be: {sentence}'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      sentence: {derive: note.body}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", body: {op: contains, value: "{sentence}"}}

  - id: note_in_folder
    revision: 2
    text:
      - macos: 'In Notes, create a {thing} titled "{title}" inside the "{folder}" {container}.'
        windows: 'In OneNote, add a {thing} titled "{title}" to the "{folder}" {container}.'
        linux: 'In Gnote, create a {thing} titled "{title}" in the "{folder}" {container}.'
      - 'Start a new "{title}" {thing} in {app} and keep it in {folder}, not in the default {container}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      folder: {derive: note.folder}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
    setup:
      - {op: item, collection: notes.folders, value: {name: "{folder}"}}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", folder: "{folder}"}

  - id: new_folder
    text:
      - macos: 'Make a new {container} in Notes called "{name}" for {thing}s.'
        windows: 'Add a new {container} called "{name}" to the notebook in OneNote, ready for {thing}s.'
        linux: 'Create a new {container} in Gnote called "{name}" to hold {thing}s.'
      - 'I want my {name} {thing}s in one place. Create a {container} named "{name}" in {app}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      name: {pool: notebook_names}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
    checker: {kind: item, collection: notes.folders, where: {name: "{name}"}}

  - id: rename_note
    revision: 2
    text:
      - 'Rename the {thing} "{pair.old}" to "{pair.new}" in {app}.'
      - 'The {thing} titled "{pair.old}" needs a clearer name. Change its title to "{pair.new}" and leave the rest of it as it is.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      pair: {pool: note_renames}
      body: {derive: pair.body}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    setup:
      - {op: item, collection: notes.notes, value: {title: "{pair.old}", body: "{body}", folder: "{home}", pinned: false, locked: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {title: "{pair.new}", body: {op: contains, value: "{body}"}}}
        - {kind: item, collection: notes.notes, where: {title: "{pair.old}"}, present: false}

  - id: delete_note
    revision: 2
    text:
      - 'Delete the {thing} "{title}" from {app}. Keep all the other {thing}s.'
      - macos: 'Select the "{title}" {thing} in Notes and move it to Recently Deleted.'
        windows: 'Delete the "{title}" {thing} in OneNote.'
        linux: 'Delete the "{title}" {thing} in Gnote.'
      - 'I do not need "{title}" any more; get rid of that {thing}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      other_note: {pool: note_pages, hidden: true}
      other: {derive: other_note.title}
      body: {derive: note.body}
      other_body: {derive: other_note.body}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    distinct: [[note, other_note]]
    setup:
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{home}", pinned: false, locked: false}}
      - {op: item, collection: notes.notes, value: {title: "{other}", body: "{other_body}", folder: "{home}", pinned: false, locked: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {title: "{title}"}, present: false}
        - {kind: item, collection: notes.notes, where: {title: "{other}"}}

  - id: append_line
    revision: 2
    text:
      - 'Add the line "{line}" at the end of the "{title}" {thing}.'
      - 'Open the "{title}" {thing} in {app} and write "{line}" below what is already there.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      line: {derive: note.more}
      body: {derive: note.body}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    setup:
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{home}", pinned: false, locked: false}}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", body: {op: matches, value: "(?s){body}.*{line}"}}

  - id: replace_text
    revision: 2
    text:
      - 'Go through the "{title}" {thing} and replace every "{pair.old}" with "{pair.new}".'
      - 'The "{title}" {thing} in {app} still says "{pair.old}" in places. Change each one to "{pair.new}".'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      pair: {pool: revisions}
      title: {derive: pair.title}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    setup:
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{pair.before}", folder: "{home}", pinned: false, locked: false}}
    # Both occurrences replaced and the rest of the text kept: the whole corrected text
    # is checked, also because the new word may contain the old one (Sept -> September).
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", body: {op: contains, value: "{pair.after}", match: exact}}

  - id: move_note
    revision: 2
    text:
      - macos: 'Move the {thing} "{title}" from the {from_folder} folder to the {to_folder} folder.'
        windows: 'Move the {thing} "{title}" from the {from_folder} section to the {to_folder} section in OneNote.'
        linux: 'Move the {thing} "{title}" from the {from_folder} notebook to the {to_folder} notebook in Gnote.'
      - 'The {thing} "{title}" is filed under {from_folder}, but it belongs in {to_folder}. Move it in {app}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      from_folder: {pool: folder_names}
      to_folder: {derive: note.folder}
      body: {derive: note.body}
    require: ["from_folder != to_folder"]
    setup:
      - {op: item, collection: notes.folders, value: {name: "{from_folder}"}}
      - {op: item, collection: notes.folders, value: {name: "{to_folder}"}}
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{from_folder}", pinned: false, locked: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {title: "{title}", folder: "{to_folder}"}}
        - {kind: item, collection: notes.notes, where: {title: "{title}"}, count: 1}

  - id: list_note
    revision: 2
    text:
      - 'Make a {thing} titled "{heading}" listing {items.0}, {items.1} and {items.2}, one per line.'
      - 'In {app}, write a "{heading}" {thing} with three lines: {items.0}, {items.1}, {items.2}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      list: {pool: note_lists}
      heading: {derive: list.heading}
      items: {derive: list.items}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {title: "{heading}", body: {op: contains, value: "{items.0}"}}}
        - {kind: item, collection: notes.notes, where: {title: "{heading}", body: {op: contains, value: "{items.1}"}}}
        - {kind: item, collection: notes.notes, where: {title: "{heading}", body: {op: contains, value: "{items.2}"}}}

  - id: rename_folder
    revision: 2
    text:
      - macos: 'Rename the "{pair.old}" {container} in Notes to "{pair.new}" without losing its {thing}s.'
        windows: 'Rename the "{pair.old}" {container} in OneNote to "{pair.new}" without losing its {thing}s.'
        linux: 'Rename the "{pair.old}" {container} in Gnote to "{pair.new}" without losing its {thing}s.'
      - 'Change the name of my {pair.old} {container} to "{pair.new}", keeping the {thing}s that are in it.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      pair: {pool: folder_renames}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
      title: {derive: pair.title}
      body: {derive: pair.body}
    setup:
      - {op: item, collection: notes.folders, value: {name: "{pair.old}"}}
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{pair.old}", pinned: false, locked: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.folders, where: {name: "{pair.new}"}}
        - {kind: item, collection: notes.folders, where: {name: "{pair.old}"}, present: false}
        - {kind: item, collection: notes.notes, where: {title: "{title}", folder: "{pair.new}"}}

  - id: delete_folder
    text:
      - macos: 'Delete the empty "{name}" {container} from Notes.'
        windows: 'Delete the empty "{name}" {container} from the notebook in OneNote.'
        linux: 'Delete the empty "{name}" {container} from Gnote.'
      - 'The {container} "{name}" in {app} has nothing in it. Remove it.'
    slots:
      name: {values: [Old Stuff, Temp, Scratch, Archive 2025, Drafts 2026, Misc Old]}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
    setup:
      - {op: item, collection: notes.folders, value: {name: "{name}"}}
    checker: {kind: item, collection: notes.folders, where: {name: "{name}"}, present: false}

  - id: contact_note
    text:
      - 'Create a {thing} titled "{person.name}" with their phone number {person.phone} and e-mail {person.email} in it.'
      - 'Save {person.name}''s details in {app}: a {thing} named after them containing {person.phone} and {person.email}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      person: {pool: people}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {title: "{person.name}", body: {op: contains, value: "{person.phone}"}}}
        - {kind: item, collection: notes.notes, where: {title: "{person.name}", body: {op: contains, value: "{person.email}"}}}

  - id: meeting_note
    text:
      - 'Start a {thing} titled "1:1 with {person.first}, {date.text}" and write "Agenda: {topic}" in it.'
      - 'I am meeting {person.first} on {date.text}. Make a {thing} in {app} called "1:1 with {person.first}, {date.text}" with the line "Agenda: {topic}".'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      person: {pool: people}
      date: {pool: dates}
      topic: {pool: agenda_topics}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "1:1 with {person.first}, {date.text}", body: {op: contains, value: "Agenda: {topic}"}}

  - id: export_note
    revision: 2
    text:
      - macos: 'Export the {thing} "{title}" as a PDF with File > Export as PDF, and save it in {folder} as "{title}.pdf".'
        windows: 'Export the OneNote {thing} "{title}" as a PDF (File > Export) and save it in {folder} as "{title}.pdf".'
        linux: 'Export the Gnote {thing} "{title}" to HTML and save it in {folder} as "{title}.html".'
      - macos: 'I need a PDF copy of my "{title}" {thing}. Save it to {folder} under the name {title}.pdf.'
        windows: 'I need a PDF copy of my "{title}" {thing}. Save it to {folder} under the name {title}.pdf.'
        linux: 'I need an HTML copy of my "{title}" {thing}. Save it to {folder} under the name {title}.html.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      note: {pool: note_pages}
      title: {derive: note.title}
      folder: {values: [Desktop, Documents]}
      ext: {values: [{macos: pdf, windows: pdf, linux: html}], hidden: true}
      body: {derive: note.body}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    setup:
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{home}", pinned: false, locked: false}}
    checker: {kind: file_exists, path: "~/{folder}/{title}.{ext}"}

  - id: note_from_file
    revision: 2
    text:
      - 'Copy the text of {file} from Documents into a new {thing} titled "{title}".'
      - 'Paste what is in Documents/{file} into {app} as a {thing} called "{title}".'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      doc: {pool: text_docs}
      file: {derive: doc.name}
      title: {values: [From My Files, Imported Text, Copied Notes, Desk Notes]}
      body: {derive: doc.content}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "{body}\n"}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", body: {op: contains, value: "{body}"}}

  - id: find_and_move
    revision: 2
    text:
      - 'One of my {thing}s mentions "{word}". Find it and move it into the {folder} {container}.'
      - 'Search {app} for the {thing} containing the word "{word}", then file that {thing} under the {folder} {container}.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      find: {pool: tagged_notes}
      word: {derive: find.word}
      folder: {derive: find.folder}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
      title: {derive: find.title}
      body: {derive: find.body}
      home: {values: [{macos: Notes, windows: Quick Notes, linux: Unfiled Notes}], hidden: true}
    setup:
      - {op: item, collection: notes.folders, value: {name: "{folder}"}}
      - {op: item, collection: notes.notes, value: {title: "{title}", body: "{body}", folder: "{home}", pinned: false, locked: false}}
    checker:
      kind: item
      collection: notes.notes
      where: {title: "{title}", folder: "{folder}"}

  - id: empty_folder
    revision: 2
    text:
      - 'Delete both {thing}s in the {folder} {container}, but keep the {container} itself.'
      - 'Clear out {folder} in {app}: remove every {thing} in that {container} and leave the {container} empty.'
    slots:
      thing: {values: [{macos: note, windows: page, linux: note}]}
      group: {pool: folder_pairs}
      folder: {derive: group.folder}
      container: {values: [{macos: folder, windows: section, linux: notebook}]}
      first: {derive: group.first.title}
      second: {derive: group.second.title}
    setup:
      - {op: item, collection: notes.folders, value: {name: "{folder}"}}
      - {op: item, collection: notes.notes, value: {title: "{first}", body: "{group.first.body}", folder: "{folder}", pinned: false, locked: false}}
      - {op: item, collection: notes.notes, value: {title: "{second}", body: "{group.second.body}", folder: "{folder}", pinned: false, locked: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: notes.notes, where: {folder: "{folder}"}, present: false}
        - {kind: item, collection: notes.folders, where: {name: "{folder}"}}
