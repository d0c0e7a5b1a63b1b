# Row 8: TextEdit / Notepad / GNOME Text Editor.
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                              plain-text files on disk ('~/Documents/notes.txt')
#   text_editor.documents              open documents: {name, text, modified, path}
#   text_editor.preferences.word_wrap  bool
#   text_editor.preferences.font_size  int, points
#   text_editor.preferences.font_family  str
#   text_editor.preferences.ruler        bool: TextEdit's ruler (Format > Text > Show Ruler);
#                                        false on the other editors, which have none
#   text_editor.preferences.status_bar   bool: Notepad's status bar (View > Status Bar);
#                                        false on the other editors, which have none
#   text_editor.preferences.line_numbers bool: GNOME Text Editor's line numbers; false on
#                                        the other editors, which have none
app: text_editor

pools:
  editor_fonts: [Courier New, Menlo, Monaco, Consolas, Georgia, Helvetica, Arial, Verdana]
  line_items:
    - [passport, charger, sunglasses]
    - [flour, butter, sugar]
    - [tent, sleeping bag, flashlight]
    - [milk, bread, apples]
    - [stamps, envelopes, tape]
    - [notebook, pens, calculator]
    - [sunscreen, towel, water bottle]
    - [batteries, light bulbs, fuses]

templates:
  - id: new_file_with_sentence
    revision: 2
    text:
      - 'Open {app}, type "{sentence}" into a new document and save it as {file} in the {folder} folder.'
      - 'Create a new text file in {app} that says "{sentence}", then save it to {folder} with the name {file}.'
      - 'I need a file called {file} in my {folder} folder containing exactly this line: "{sentence}". Use {app}.'
    slots:
      doc: {pool: text_docs}
      sentence: {derive: doc.content}
      file: {derive: doc.name}
      folder: {values: [Documents, Desktop, Downloads]}
    checker: {kind: file_content, path: "~/{folder}/{file}", equals: "{sentence}"}

  - id: list_one_per_line
    text:
      - 'Write a list with {items.0}, {items.1} and {items.2} in {app}, one item per line, and save it as {file} on the Desktop.'
      - 'Use {app} to make a three-line list ({items.0}, {items.1}, {items.2}) and save it to the Desktop as {file}.'
    slots:
      items: {pool: line_items}
      file: {values: [packing-list.txt, shopping-list.txt, checklist.txt, list.txt]}
    checker:
      kind: file_content
      path: "~/Desktop/{file}"
      contains: ["{items.0}", "{items.1}", "{items.2}"]

  - id: append_line
    text:
      - 'Open {file} from {folder} in {app}, add the line "{note}" at the end, and save it.'
      - 'Add "{note}" as a new last line of {file} in your {folder} folder and save the change in {app}.'
    slots:
      file: {values: [todo.txt, notes.txt, reminders.txt, agenda.txt]}
      folder: {values: [Documents, Desktop]}
      note: {pool: short_notes}
    setup:
      - {op: file, path: "~/{folder}/{file}", content: "Things to remember:\n"}
    checker: {kind: file_content, path: "~/{folder}/{file}", ends_with: "{note}"}

  - id: prepend_heading
    revision: 2
    text:
      - 'Put the heading "{heading}" on the first line of {file} in Documents, above what is already there, and save it with {app}.'
      - 'In {app}, open Documents/{file} and insert "{heading}" as its new first line. Save when done.'
    slots:
      doc: {pool: text_docs}
      heading: {derive: doc.heading}
      file: {derive: doc.name}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "{doc.content}\n"}
    checker: {kind: file_content, path: "~/Documents/{file}", starts_with: "{heading}", contains: "{doc.content}"}

  - id: replace_word
    revision: 2
    text:
      - 'In {file} on the Desktop, replace every "{pair.old}" with "{pair.new}" and save the file.'
      - 'Open the Desktop file {file} in {app}, change all occurrences of "{pair.old}" to "{pair.new}", then save.'
      - 'Use Find and Replace in {app} to turn "{pair.old}" into "{pair.new}" throughout {file} (Desktop), and save it.'
    slots:
      pair: {pool: revisions}
      file: {derive: pair.file}
    setup:
      - {op: file, path: "~/Desktop/{file}", content: "{pair.before}\n"}
    # Both occurrences replaced and the rest kept: the whole corrected line is checked
    # (also because the new word may contain the old one: Sept -> September).
    checker: {kind: file_content, path: "~/Desktop/{file}", contains: "{pair.after}", match: exact}

  - id: save_copy_as
    text:
      - 'Open {src} from Documents in {app} and save a copy of it as {dst} in the same folder.'
      - 'Duplicate the document {src} (Documents) under the new name {dst} using {app}; keep the original.'
    slots:
      src: {values: [notes.txt, agenda.txt, recipe.txt, draft.txt]}
      dst: {values: [notes-backup.txt, agenda-final.txt, recipe-copy.txt, draft-v2.txt, archive.txt]}
    distinct: [[src, dst]]
    setup:
      - {op: file, path: "~/Documents/{src}", content: "Version one of {src}.\n"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{dst}", contains: "Version one of {src}."}
        - {kind: file_exists, path: "~/Documents/{src}"}

  - id: save_unsaved_document
    revision: 2
    text:
      - 'The {app} window has an unsaved document. Save it in {folder} as {file}.'
      - 'Save the untitled {app} document that is already open, naming it {file} and putting it in {folder}.'
    slots:
      folder: {values: [Documents, Desktop, Downloads]}
      doc: {pool: text_docs}
      file: {derive: doc.name}
      body: {derive: doc.content}
    setup:
      - {op: item, collection: text_editor.documents, value: {name: Untitled, text: "{body}", modified: true, path: null}}
    checker: {kind: file_content, path: "~/{folder}/{file}", equals: "{body}"}

  - id: word_wrap_on
    text:
      - macos: 'Make TextEdit wrap long lines to the window (Format > Wrap to Window).'
        windows: 'Turn on Word Wrap in Notepad so long lines fit the window.'
        linux: 'Turn on text wrapping in GNOME Text Editor so long lines fit the window.'
      - 'Long lines run off the side of the {app} window. Make them wrap instead.'
    setup:
      - {op: state, path: text_editor.preferences.word_wrap, value: false}
    checker: {kind: state, path: text_editor.preferences.word_wrap, value: true}
    # No slots: this template yields a single task.

  - id: font_size
    text:
      - 'Change the {app} font size to {size} points.'
      - 'Set the text size in {app} to {size} pt so it is easier to read.'
      - 'Make {app} show text at {size}-point size.'
    slots:
      size: {pool: font_sizes}
    setup:
      - {op: state, path: text_editor.preferences.font_size, value: 13}
    require: ["size != 13"]
    checker: {kind: state, path: text_editor.preferences.font_size, value: "{size}"}

  - id: font_family
    text:
      - 'Switch the font {app} uses to {font}.'
      - 'In {app}, pick {font} as the editor font.'
    slots:
      font: {pool: editor_fonts}
    setup:  # a starting font outside the pool, so no task starts done
      - {op: state, path: text_editor.preferences.font_family, value: Times New Roman}
    checker: {kind: state, path: text_editor.preferences.font_family, value: "{font}"}

  - id: delete_line
    text:
      - 'Remove the line "{item}" from {file} in Documents and save the file in {app}.'
      - 'I have finished "{item}". Delete that line from Documents/{file} and save.'
    slots:
      item: {pool: todo_items}
      file: {values: [todo.txt, chores.txt, errands.txt]}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "Check the mail\n{item}\nWater the plants\n"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", not_contains: "{item}"}
        - {kind: file_content, path: "~/Documents/{file}", contains: ["Check the mail", "Water the plants"]}

  - id: copy_file_contents
    revision: 2
    text:
      - 'Copy everything in {src} into a new file named {dst}, both in Documents, using {app}.'
      - 'Using copy and paste in {app}, put the full text of Documents/{src} into a new document and save it as Documents/{dst}.'
    slots:
      doc: {pool: text_docs}
      src: {derive: doc.name}
      dst: {derive: "'copy-of-' + doc.name"}
      body: {derive: doc.content}
    setup:
      - {op: file, path: "~/Documents/{src}", content: "{body}"}
    checker: {kind: file_content, path: "~/Documents/{dst}", equals: "{body}"}

  - id: note_to_person
    text:
      - 'Write a short note for {person.first} in {app} that reads "Hi {person.first}! {note}." and save it on the Desktop as note-for-{person.first}.txt.'
      - 'Leave {person.name} a message in a text file: "Hi {person.first}! {note}." Save it to the Desktop as note-for-{person.first}.txt with {app}.'
    slots:
      person: {pool: people}
      note: {pool: short_notes}
    checker: {kind: file_content, path: "~/Desktop/note-for-{person.first}.txt", equals: "Hi {person.first}! {note}."}

  - id: close_without_saving
    revision: 2
    text:
      - 'Close the open {app} document without saving the changes made to {file}.'
      - 'Someone typed over {file} in {app} by mistake. Close it and discard the unsaved edits so the file stays as it was.'
    slots:
      doc: {pool: text_docs}
      file: {derive: doc.name}
      body: {derive: doc.content}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "{body}"}
      - {op: item, collection: text_editor.documents, value: {name: "{file}", text: "DELETE ME", modified: true, path: "~/Documents/{file}"}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", equals: "{body}"}
        - {kind: item, collection: text_editor.documents, where: {name: "{file}"}, present: false}

  - id: status_bar
    revision: 2
    text:
      - macos: 'Turn on TextEdit''s ruler with Format > Text > Show Ruler.'
        windows: 'Show the status bar at the bottom of the Notepad window (View > Status bar).'
        linux: 'Turn on line numbers in GNOME Text Editor.'
    slots:
      pref: {values: [{macos: ruler, windows: status_bar, linux: line_numbers}], hidden: true}
    setup:
      - {op: state, path: "text_editor.preferences.{pref}", value: false}
    checker: {kind: state, path: "text_editor.preferences.{pref}", value: true}
    # One logical task, "show the editor's own extra display row": TextEdit's ruler,
    # Notepad's status bar, GNOME Text Editor's line numbers (no editor has the other
    # two). Each is its own state key, so a key means one thing on every OS.

  - id: date_heading
    text:
      - 'Start a new document with the line "{heading}: {date.text}", then save it as {heading_file}.txt in Documents.'
      - 'Create Documents/{heading_file}.txt in {app}; its only line should be "{heading}: {date.text}".'
    slots:
      heading: {values: [Minutes, Agenda, Checklist, Plan]}
      date: {pool: dates}
      heading_file: {derive: "lower(heading)"}
    checker: {kind: file_content, path: "~/Documents/{heading_file}.txt", equals: "{heading}: {date.text}"}

  - id: two_line_address
    text:
      - 'Type {person.name}''s contact details in {app}: their name on the first line and {person.email} on the second. Save as {person.first}-contact.txt in Documents.'
      - 'Make a text file Documents/{person.first}-contact.txt with two lines: "{person.name}" and "{person.email}".'
    slots:
      person: {pool: people}
    checker:
      kind: file_content
      path: "~/Documents/{person.first}-contact.txt"
      starts_with: "{person.name}"
      contains: "{person.email}"
