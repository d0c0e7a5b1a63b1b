# Row 1: Finder / File Explorer / Files (GNOME Files, Nautilus).
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                            files and folders on disk ('~/Documents/Invoices',
#                                    '~/Downloads/lease.pdf'); 'trash:NAME' is an item in
#                                    the Trash / Recycle Bin
#   file_manager.trash_origins       list of {name: str, original_path: str}: where Put Back
#                                    (Finder) / Restore (File Explorer, Files) returns each
#                                    item of the Trash / Recycle Bin
#   file_manager.current_folder      str: folder shown in the front window ('~/Documents';
#                                    '~' is the home folder)
#   file_manager.view                str: view of the front window. Finder: icons, list,
#                                    columns, gallery; File Explorer: extra_large_icons,
#                                    large_icons, medium_icons, small_icons, list, details,
#                                    tiles, content; Files: grid, list
#   file_manager.sort_by             str: sort key of the front window: name, date_modified,
#                                    size, kind (Finder's Kind, File Explorer's and Files' Type)
#   file_manager.show_hidden         bool: hidden files are shown (Finder Shift-Command-Period,
#                                    File Explorer View > Show > Hidden items, Files Ctrl+H)
#   file_manager.sidebar_favorites   list of str: folder paths in the Finder sidebar's
#                                    Favorites / pinned to File Explorer's Quick access /
#                                    bookmarked in the Files sidebar
#   file_manager.tags                list of {path: str, tag: str}: Finder tags (tag is the tag
#                                    name: Red, Orange, Yellow, Green, Blue, Purple, Gray or a
#                                    custom one); File Explorer's Favorites on Home are tag
#                                    'favorite'; starred items in Files are tag 'starred'
#   system.default_apps.<ext>        str: app id that opens files with that extension by
#                                    default ('pdf': 'document_viewer'), set with Get Info >
#                                    Open with > Change All / Properties > Opens with /
#                                    Open With > Always use for this file type
app: file_manager

pools:
  fm_file_groups:
    - {folder: Tax Documents, files: [tax-return-2025.pdf, property-tax-bill.pdf]}
    - {folder: Vacation Photos, files: [beach-sunset.jpg, mountain-trail.jpg]}
    - {folder: Receipts, files: [receipt-0931.pdf, receipt-scan.png]}
    - {folder: Manuals, files: [user-manual.pdf, router-setup-guide.pdf]}
    - {folder: Client Contracts, files: [contract-northwind.pdf, contract-fabrikam.pdf]}
    - {folder: Travel, files: [boarding-pass.pdf, hotel-booking.pdf]}
    - {folder: Bills, files: [bank-statement-march.pdf, electricity-bill-january.pdf]}
  fm_renames:
    - {old: IMG_2041.jpg, new: lisbon-beach.jpg, folder: Pictures}
    - {old: scan0001.pdf, new: passport-scan.pdf, folder: Documents}
    - {old: Document1.docx, new: Cover Letter - Contoso.docx, folder: Documents}
    - {old: download.pdf, new: lease-2027.pdf, folder: Downloads}
    - {old: Recording 3.m4a, new: interview-maria-lopez.m4a, folder: Music}
    - {old: final_FINAL_v3.pptx, new: Board Review.pptx, folder: Desktop}
    - {old: Screenshot 2026-11-02 at 10.14.55.png, new: error-message.png, folder: Desktop}
    - {old: IMG_3187.jpg, new: cat-sleeping.jpg, folder: Pictures}
  fm_duplicates:
    - {file: Resume.docx, copy: Resume - Marketing.docx}
    - {file: Invoice Template.docx, copy: Invoice 1043.docx}
    - {file: budget.xlsx, copy: budget-2027.xlsx}
    - {file: Trip Itinerary.docx, copy: Trip Itinerary - Lisbon.docx}
    - {file: Kickoff Deck.pptx, copy: Kickoff Deck - Fabrikam.pptx}
    - {file: timesheet.xlsx, copy: timesheet-january.xlsx}
  fm_download_junk: [old-invoice.pdf, setup-notes.txt, photos-backup.zip, IMG_3187.jpg, brochure-2025.pdf, meeting-recording.wav, drivers.7z, flyer-draft.png]
  fm_sensitive_files: [passwords-hint.txt, bank-statement-march.pdf, tax-return-2025.pdf, passport-photo.jpg, salary-offer.pdf, medical-results.pdf]
  fm_trash_junk:
    - [old-draft.txt, IMG_0001.jpg]
    - [budget-old.xlsx, flyer-v1.png]
    - [notes-2025.txt, song-demo.mp3]
    - [Untitled.docx, screenshot-login.png]
  fm_lost_files:  # a file and the deep Documents subfolder it fits in
    - {file: invoice-0877.pdf, deep: Archive/2025/Misc}
    - {file: website-style-guide.pdf, deep: Old Projects/Website/assets}
    - {file: contoso-mockups.pdf, deep: Client Work/Contoso/Drafts}
    - {file: contoso-proposal-v1.pdf, deep: Client Work/Contoso/Drafts}
    - {file: biology-handout.pdf, deep: School/Semester 2/Handouts}
    - {file: history-reading-list.pdf, deep: School/Semester 2/Handouts}
    - {file: q3-budget-summary.pdf, deep: Budget/Quarterly/Q3}
  fm_views:
    - folder: Documents
      view: {macos: {label: List, key: list, start: icons}, windows: {label: Details, key: details, start: large_icons}, linux: {label: List, key: list, start: grid}}
    - folder: Pictures
      view: {macos: {label: Gallery, key: gallery, start: list}, windows: {label: Large icons, key: large_icons, start: details}, linux: {label: Grid, key: grid, start: list}}
    - folder: Downloads
      view: {macos: {label: Columns, key: columns, start: icons}, windows: {label: List, key: list, start: large_icons}, linux: {label: List, key: list, start: grid}}
    - folder: Desktop
      view: {macos: {label: Icon, key: icons, start: list}, windows: {label: Medium icons, key: medium_icons, start: details}, linux: {label: Grid, key: grid, start: list}}
    - folder: Music
      view: {macos: {label: List, key: list, start: columns}, windows: {label: Details, key: details, start: tiles}, linux: {label: List, key: list, start: grid}}
    - folder: Videos
      view: {macos: {label: Gallery, key: gallery, start: icons}, windows: {label: Content, key: content, start: details}, linux: {label: Grid, key: grid, start: list}}
  fm_sort_keys:
    - {key: name, start: date_modified, label: name}
    - {key: date_modified, start: name, label: {macos: date modified, windows: date modified, linux: last modified}}
    - {key: size, start: name, label: size}
    - {key: kind, start: name, label: {macos: kind, windows: type, linux: type}}
  fm_hidden_places:
    - {path: "~", name: {macos: your home folder, windows: your user folder, linux: your Home folder}}
    - {path: "~/Documents", name: Documents}
    - {path: "~/Desktop", name: the Desktop}
    - {path: "~/Downloads", name: Downloads}
    - {path: "~/Documents/Old Projects", name: Documents/Old Projects}
  fm_taggable: [Lease Agreement.docx, Quarterly Report.docx, tax-return-2025.pdf, Project Proposal.docx, insurance-policy.pdf, Thesis Draft.docx, budget.xlsx]
  fm_tag_marks:
    - {macos: Red, windows: favorite, linux: starred}
    - {macos: Orange, windows: favorite, linux: starred}
    - {macos: Green, windows: favorite, linux: starred}
    - {macos: Blue, windows: favorite, linux: starred}
    - {macos: Purple, windows: favorite, linux: starred}
  fm_default_apps:
    - {ext: pdf, sample: user-manual.pdf, id: chrome, start: document_viewer, app: {macos: Google Chrome, windows: Google Chrome, linux: Chromium}}
    - {ext: txt, sample: notes.txt, id: vscode, start: text_editor, app: Visual Studio Code}
    - {ext: csv, sample: contacts.csv, id: spreadsheet, start: text_editor, app: {macos: Numbers, windows: Excel, linux: LibreOffice Calc}}
    - {ext: html, sample: index.html, id: web_browser, start: vscode, app: {macos: Safari, windows: Microsoft Edge, linux: Firefox}}
    - {ext: md, sample: README.md, id: vscode, start: text_editor, app: Visual Studio Code}
    - {ext: mp3, sample: podcast-episode-12.mp3, id: music, start: video_player, app: {macos: Music, windows: Media Player, linux: Rhythmbox}}

templates:
  - id: create_folder
    text:
      - 'Create a new folder named "{name}" in the {folder} folder using {app}.'
      - 'I need an empty folder called "{name}" inside my {folder} folder. Can you make it in {app}?'
      - macos: 'Open the {folder} folder in Finder, choose File > New Folder and name the new folder "{name}".'
        windows: 'Open the {folder} folder in File Explorer, click New > Folder and name the new folder "{name}".'
        linux: 'Open the {folder} folder in Files, right-click an empty spot, choose New Folder and name it "{name}".'
    slots:
      name: {pool: new_folder_names}
      folder: {values: [Documents, Desktop, Downloads, Pictures]}
    checker: {kind: file_exists, path: "~/{folder}/{name}"}

  - id: organize_into_new_folder
    text:
      - 'Make a folder called "{group.folder}" in Documents and move {group.files.0} and {group.files.1} from Downloads into it.'
      - 'Tidy up my Downloads folder: {group.files.0} and {group.files.1} belong in a new Documents folder named "{group.folder}". Move them there with {app}.'
      - 'Can you create Documents/{group.folder} in {app} and move both {group.files.0} and {group.files.1} out of Downloads into it?'
    slots:
      group: {pool: fm_file_groups}
    setup:
      - {op: file, path: "~/Downloads/{group.files.0}", content: "{group.files.0}"}
      - {op: file, path: "~/Downloads/{group.files.1}", content: "{group.files.1}"}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{group.folder}/{group.files.0}"}
        - {kind: file_exists, path: "~/Documents/{group.folder}/{group.files.1}"}
        - {kind: file_absent, path: "~/Downloads/{group.files.0}"}
        - {kind: file_absent, path: "~/Downloads/{group.files.1}"}

  - id: rename_item
    text:
      - 'Rename "{r.old}" in {r.folder} to "{r.new}".'
      - 'The file "{r.old}" in my {r.folder} folder has a meaningless name. Change it to "{r.new}" in {app}.'
      - macos: 'In Finder, select "{r.old}" in {r.folder}, press {os.enter} and rename it "{r.new}".'
        windows: 'In File Explorer, select "{r.old}" in {r.folder}, press F2 and rename it "{r.new}".'
        linux: 'In Files, select "{r.old}" in {r.folder}, press F2 and rename it "{r.new}".'
    slots:
      r: {pool: fm_renames}
    setup:
      - {op: file, path: "~/{r.folder}/{r.old}", content: "original item {r.old}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{r.folder}/{r.new}", contains: "original item {r.old}"}
        - {kind: file_absent, path: "~/{r.folder}/{r.old}"}

  - id: move_file
    revision: 2
    text:
      - 'Move {file} from Downloads into the "{dest}" folder in Documents.'
      - '{file} is sitting in my Downloads folder. Put it in Documents/{dest} instead; move it, don''t copy it.'
      - 'Use {app} to drag {file} out of Downloads and drop it into the {dest} folder inside Documents.'
    slots:
      doc: {pool: filed_documents}
      file: {derive: doc.file}
      dest: {derive: doc.folder}
    setup:
      - {op: folder, path: "~/Documents/{dest}"}
      - {op: file, path: "~/Downloads/{file}", content: "contents of {file}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{dest}/{file}", contains: "contents of {file}"}
        - {kind: file_absent, path: "~/Downloads/{file}"}

  - id: copy_file
    text:
      - 'Copy {file} from the {src} folder to the {dest} folder, keeping the original where it is.'
      - 'I want {file} in my {dest} folder as well. Put a copy there from {src} and leave the original alone.'
      - macos: 'In Finder, copy {file} in {src} with {os.mod}-C and paste it into the {dest} folder with {os.mod}-V.'
        windows: 'In File Explorer, copy {file} in {src} with {os.mod}+C and paste it into the {dest} folder with {os.mod}+V.'
        linux: 'In Files, copy {file} in {src} with {os.mod}+C and paste it into the {dest} folder with {os.mod}+V.'
    slots:
      file: {pool: doc_files}
      src: {values: [Documents, Downloads, Desktop]}
      dest: {values: [Desktop, Documents, Downloads]}
    distinct: [[src, dest]]
    setup:
      - {op: file, path: "~/{src}/{file}", content: "contents of {file}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{dest}/{file}", contains: "contents of {file}"}
        - {kind: file_content, path: "~/{src}/{file}", contains: "contents of {file}"}

  - id: duplicate_file
    text:
      - macos: 'Duplicate {d.file} in Documents with File > Duplicate, then rename the copy "{d.copy}".'
        windows: 'Copy and paste {d.file} inside Documents to make a second copy, then rename that copy "{d.copy}".'
        linux: 'Copy and paste {d.file} inside Documents to make a second copy, then rename that copy "{d.copy}".'
      - 'I need a second copy of Documents/{d.file} named "{d.copy}" in the same folder, with the original left untouched.'
      - 'Using {app}, duplicate {d.file} from the Documents folder and call the duplicate "{d.copy}".'
    slots:
      d: {pool: fm_duplicates}
    setup:
      - {op: file, path: "~/Documents/{d.file}", content: "template contents of {d.file}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{d.copy}", contains: "template contents of {d.file}"}
        - {kind: file_content, path: "~/Documents/{d.file}", contains: "template contents of {d.file}"}

  - id: move_to_trash
    text:
      - 'Delete {file} from Downloads by moving it to the {os.trash}.'
      - 'I don''t need {file} in my Downloads folder anymore. Send it to the {os.trash} with {app}.'
      - macos: 'Select {file} in Downloads in Finder and press {os.mod}-{os.backspace} to move it to the Trash.'
        windows: 'Select {file} in Downloads in File Explorer and press Delete to send it to the Recycle Bin.'
        linux: 'Select {file} in Downloads in Files and press Delete to move it to the Trash.'
    slots:
      file: {pool: fm_download_junk}
    setup:
      - {op: file, path: "~/Downloads/{file}", content: "contents of {file}"}
    checker:
      kind: all
      checks:
        - {kind: file_absent, path: "~/Downloads/{file}"}
        - {kind: file_exists, path: "trash:{file}"}

  - id: delete_permanently
    text:
      - macos: 'Permanently delete {file} from the {folder} folder without putting it in the Trash: hold {os.alt} in Finder''s File menu and choose Delete Immediately.'
        windows: 'Permanently delete {file} from the {folder} folder so that it skips the Recycle Bin (select it in File Explorer and press Shift+Delete).'
        linux: 'Permanently delete {file} from the {folder} folder so that it skips the Trash (select it in Files and press Shift+Delete).'
      - 'Get rid of {folder}/{file} for good. It must not end up in the {os.trash}.'
    slots:
      file: {pool: fm_sensitive_files}
      folder: {values: [Desktop, Downloads, Documents]}
    setup:
      - {op: file, path: "~/{folder}/{file}", content: "private: {file}"}
    checker:
      kind: all
      checks:
        - {kind: file_absent, path: "~/{folder}/{file}"}
        - {kind: file_absent, path: "trash:{file}"}

  - id: restore_from_trash
    text:
      - macos: 'Open the Trash in Finder and use Put Back to return {file} to its {origin} folder.'
        windows: 'Open the Recycle Bin and restore {file} so it goes back to its {origin} folder.'
        linux: 'Open the Trash in Files and restore {file} so it goes back to its {origin} folder.'
      - 'I deleted {file} by mistake. Get it back out of the {os.trash} and into my {origin} folder, where it was before.'
      - 'Please recover {file} from the {os.trash}; it should end up in the {origin} folder again.'
    slots:
      file: {pool: doc_files}
      origin: {values: [Documents, Desktop, Downloads]}
    setup:
      - {op: file, path: "trash:{file}", content: "contents of {file}"}
      - {op: item, collection: file_manager.trash_origins, value: {name: "{file}", original_path: "~/{origin}/{file}"}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{origin}/{file}", contains: "contents of {file}"}
        - {kind: file_absent, path: "trash:{file}"}

  - id: empty_trash_keep_one
    text:
      - 'Empty the {os.trash}, but first put {keep} back in the {origin} folder: I still need that one.'
      - 'Before you empty the {os.trash}, rescue {keep} (it came from {origin}). Everything else in there can be deleted for good.'
      - macos: 'In Finder, put {keep} back from the Trash into the {origin} folder, then choose Finder > Empty Trash.'
        windows: 'Restore {keep} from the Recycle Bin to the {origin} folder, then empty the Recycle Bin.'
        linux: 'In Files, restore {keep} from the Trash to the {origin} folder, then click Empty Trash.'
    slots:
      keep: {pool: txt_files}
      origin: {values: [Documents, Desktop]}
      junk: {pool: fm_trash_junk, hidden: true}
    setup:
      - {op: file, path: "trash:{keep}", content: "keep {keep}"}
      - {op: file, path: "trash:{junk.0}", content: "junk"}
      - {op: file, path: "trash:{junk.1}", content: "junk"}
      - {op: item, collection: file_manager.trash_origins, value: {name: "{keep}", original_path: "~/{origin}/{keep}"}}
      - {op: item, collection: file_manager.trash_origins, value: {name: "{junk.0}", original_path: "~/Documents/{junk.0}"}}
      - {op: item, collection: file_manager.trash_origins, value: {name: "{junk.1}", original_path: "~/Desktop/{junk.1}"}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{origin}/{keep}", contains: "keep {keep}"}
        - {kind: file_absent, path: "trash:{keep}"}
        - {kind: file_absent, path: "trash:{junk.0}"}
        - {kind: file_absent, path: "trash:{junk.1}"}
        - {kind: file_absent, path: "~/Documents/{junk.0}"}
        - {kind: file_absent, path: "~/Desktop/{junk.1}"}

  - id: compress_folder
    revision: 2
    text:
      - 'Compress the "{folder}" folder in Documents into {folder}.zip, next to the folder.'
      - 'I need to email my whole {folder} folder from Documents. Zip it up into {folder}.zip with {app}, and keep the original folder.'
      - macos: 'In Finder, {os.right_click} the {folder} folder in Documents and choose Compress to get {folder}.zip.'
        windows: 'In File Explorer, right-click the {folder} folder in Documents and choose Compress to ZIP file to get {folder}.zip.'
        linux: 'In Files, right-click the {folder} folder in Documents, choose Compress, and create {folder}.zip as a .zip archive.'
    slots:
      folder: {pool: work_folders}
    setup:
      - {op: file, path: "~/Documents/{folder}/summary.txt", content: "summary"}
      - {op: file, path: "~/Documents/{folder}/notes.txt", content: "notes"}
    checker:
      kind: all
      checks:
        - {kind: archive, path: "~/Documents/{folder}.zip", contains: ["{folder}/summary.txt", "{folder}/notes.txt"], only: true}
        - {kind: file_exists, path: "~/Documents/{folder}/summary.txt"}
        - {kind: file_exists, path: "~/Documents/{folder}/notes.txt"}

  - id: change_view
    text:
      - 'Open your {v.folder} folder in {app} and switch it to {v.view.label} view.'
      - 'I''d like to see my {v.folder} folder in {v.view.label} view. Go there in {app} and change the view.'
      - 'Show the contents of the {v.folder} folder in {app} using the {v.view.label} view.'
    slots:
      v: {pool: fm_views}
    setup:
      - {op: state, path: file_manager.current_folder, value: "~"}
      - {op: state, path: file_manager.view, value: "{v.view.start}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: file_manager.current_folder, value: "~/{v.folder}"}
        - {kind: state, path: file_manager.view, value: "{v.view.key}"}

  - id: sort_items
    text:
      - 'In {app}, open the {folder} folder and sort its contents by {s.label}.'
      - 'Sort the items in my {folder} folder by {s.label} so I can find things faster.'
      - 'Can you make {app} list the {folder} folder sorted by {s.label}?'
    slots:
      folder: {values: [Downloads, Documents, Desktop, Pictures, Music]}
      s: {pool: fm_sort_keys}
    setup:
      - {op: state, path: file_manager.current_folder, value: "~"}
      - {op: state, path: file_manager.sort_by, value: "{s.start}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: file_manager.current_folder, value: "~/{folder}"}
        - {kind: state, path: file_manager.sort_by, value: "{s.key}"}

  - id: show_hidden_files
    text:
      - macos: 'Open {place.name} in Finder and press Shift-{os.mod}-Period so the hidden files show up.'
        windows: 'Open {place.name} in File Explorer and turn on View > Show > Hidden items so the hidden files show up.'
        linux: 'Open {place.name} in Files and press {os.mod}+H so the hidden files show up.'
      - 'I need to see the hidden files in {place.name}. Make {app} show them, and open that folder.'
    slots:
      place: {pool: fm_hidden_places}
    setup:
      - {op: folder, path: "~/Documents/Old Projects"}
      - {op: state, path: file_manager.show_hidden, value: false}
      - {op: state, path: file_manager.current_folder, value: "~/Pictures"}
    checker:
      kind: all
      checks:
        - {kind: state, path: file_manager.show_hidden, value: true}
        - {kind: state, path: file_manager.current_folder, value: "{place.path}"}

  - id: add_sidebar_favorite
    text:
      - macos: 'Add the {folder} folder from Documents to Favorites in the Finder sidebar.'
        windows: 'Pin the {folder} folder from Documents to Quick access in File Explorer.'
        linux: 'Bookmark the {folder} folder from Documents in Files so it shows in the sidebar.'
      - macos: 'I open Documents/{folder} all the time. Put it in the Finder sidebar so it is one click away.'
        windows: 'I open Documents/{folder} all the time. Pin it to Quick access in the File Explorer navigation pane so it is one click away.'
        linux: 'I open Documents/{folder} all the time. Add it to the Files sidebar as a bookmark so it is one click away.'
    slots:
      folder: {pool: work_folders}
    setup:
      - {op: folder, path: "~/Documents/{folder}"}
      - {op: state, path: file_manager.sidebar_favorites, value: ["~/Desktop", "~/Documents", "~/Downloads"]}
    checker: {kind: state, path: file_manager.sidebar_favorites, op: contains, value: "~/Documents/{folder}"}

  - id: tag_or_star_file
    text:
      - macos: 'Give "{file}" in Documents the {mark} tag in Finder.'
        windows: 'Add "{file}" from Documents to Favorites in File Explorer so it shows on the Home page.'
        linux: 'Star "{file}" in your Documents folder in Files so it appears under Starred.'
      - macos: 'Mark Documents/{file} as important by tagging it {mark} in Finder.'
        windows: 'Mark Documents/{file} as important by adding it to Favorites in File Explorer.'
        linux: 'Mark Documents/{file} as important by starring it in Files.'
    slots:
      file: {pool: fm_taggable}
      mark: {pool: fm_tag_marks, hidden: true}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "contents of {file}"}
    checker: {kind: item, collection: file_manager.tags, where: {path: "~/Documents/{file}", tag: "{mark}"}}
    # The tag is the part that differs by OS: a Finder colour tag, File Explorer's
    # Favorites, or a star in Files (see file_manager.tags above).

  - id: default_app_for_type
    text:
      - macos: 'Make every .{d.ext} file open in {d.app} by default: select {d.sample} in Documents, choose File > Get Info, pick {d.app} under "Open with" and click Change All.'
        windows: 'Make every .{d.ext} file open in {d.app} by default: open the Properties of {d.sample} in Documents, click Change next to "Opens with" and choose {d.app}.'
        linux: 'Make every .{d.ext} file open in {d.app} by default: right-click {d.sample} in Documents, choose Open With, pick {d.app} and turn on "Always use for this file type".'
      - 'I want .{d.ext} files to open in {d.app} from now on. Change the default app in {app}, starting from {d.sample} in my Documents folder.'
    slots:
      d: {pool: fm_default_apps}
    setup:
      - {op: file, path: "~/Documents/{d.sample}", content: "sample {d.ext} file"}
      - {op: state, path: "system.default_apps.{d.ext}", value: "{d.start}"}
    checker: {kind: state, path: "system.default_apps.{d.ext}", value: "{d.id}"}

  - id: find_and_move
    revision: 2
    text:
      - 'I saved {file} somewhere inside Documents and can''t find it. Search for it in {app} and move it to the {dest} folder.'
      - 'Use the search in {app} to locate {file}, which is buried in a subfolder of Documents, then move it to my {dest} folder.'
      - 'Find {file} (it is somewhere under Documents) and put it in the {dest} folder; moving it is fine.'
    slots:
      lost: {pool: fm_lost_files}
      file: {derive: lost.file}
      dest: {values: [Desktop, Downloads]}
      deep: {derive: lost.deep}
    setup:
      - {op: file, path: "~/Documents/{deep}/{file}", content: "contents of {file}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{dest}/{file}", contains: "contents of {file}"}
        - {kind: file_absent, path: "~/Documents/{deep}/{file}"}
