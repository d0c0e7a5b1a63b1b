# Row 33: Stickies / Sticky Notes / Xpad.
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                  text files a task reads or writes ('~/Desktop/reminder.txt')
#   sticky_notes.notes     list of notes on screen: {text: str (the whole text, lines
#                          separated by newlines), color: str (yellow | blue | green | pink |
#                          purple | gray: the Stickies Color menu, the Sticky Notes colour
#                          circles, the Xpad pad's background colour; new notes are
#                          yellow), open: bool (optional, default true: false for a
#                          note whose window was closed in Sticky Notes or Xpad, which
#                          keep it; closing a Stickies note deletes it)}. Deleted notes
#                          leave the list.
app: sticky_notes

pools:
  sticky_colors: [blue, green, pink, purple, gray]
  sticky_edits:
    - {before: "Dentist appointment at 10:00", after: "Dentist appointment at 11:30", old: "10:00", new: "11:30"}
    - {before: "Pick up Sam at 4 PM", after: "Pick up Mia at 4 PM", old: Sam, new: Mia}
    - {before: "Team lunch on Thursday", after: "Team lunch on Friday", old: Thursday, new: Friday}
    - {before: "Gate code 4821", after: "Gate code 7390", old: "4821", new: "7390"}
    - {before: "Buy 2 bags of flour", after: "Buy 5 bags of flour", old: "2 bags", new: "5 bags"}
    - {before: "Call the landlord about the heater", after: "Call the plumber about the heater", old: landlord, new: plumber}
    - {before: "Book club meets in Room 12", after: "Book club meets in Room 14", old: Room 12, new: Room 14}
  sticky_trios:
    - [eggs, spinach, feta]
    - [stamps, envelopes, tape]
    - [passport, charger, sunglasses]
    - [send invoice, call bank, file receipts]
    - [water plants, feed cat, take out recycling]
    - [slides, handouts, clicker]
  appointments: [Dentist, Haircut, Parent meeting, Car service, Eye exam, Vet visit]
  done_markers: [DONE, FINISHED, OLD, X]

templates:
  - id: new_note
    text:
      - 'Create a new sticky note that says "{note}".'
      - macos: 'In Stickies, choose File > New Note and type "{note}".'
        windows: 'In Sticky Notes, click + to start a new note and type "{note}".'
        linux: 'Open a new pad in Xpad and type "{note}".'
      - 'I want "{note}" on a sticky note where I can see it. Use {app}.'
    slots:
      note: {pool: short_notes}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: "{note}"}}

  - id: new_colored_note
    text:
      - 'Make a {color} sticky note with the text "{note}".'
      - macos: 'Create a new note in Stickies that says "{note}", then pick {color} from the Color menu.'
        windows: 'Create a new note in Sticky Notes that says "{note}", then open its Menu (...) and choose the {color} color.'
        linux: 'Create a new Xpad pad that says "{note}" and set its background color to {color} in the pad''s Properties.'
    slots:
      note: {pool: short_notes}
      color: {pool: sticky_colors}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: "{note}", color: "{color}"}}

  - id: recolor_note
    text:
      - 'Change the color of the sticky note "{note}" to {color}.'
      - 'The note that says "{note}" gets lost among the yellow ones. Make it {color} in {app}.'
    slots:
      note: {pool: short_notes}
      color: {pool: sticky_colors}
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{note}", color: yellow}}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: "{note}", color: "{color}"}}

  - id: edit_text
    text:
      - 'On the sticky note "{edit.before}", change "{edit.old}" to "{edit.new}".'
      - 'Plans changed: edit the note that reads "{edit.before}" so it says "{edit.after}" instead.'
    slots:
      edit: {pool: sticky_edits}
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{edit.before}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: "{edit.after}"}}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{edit.before}"}, present: false}

  - id: append_line
    text:
      - 'Add a second line, "{line}", to the sticky note that says "{note}".'
      - 'On the sticky note "{note}", write "{line}" on a new line underneath.'
    slots:
      note: {pool: short_notes}
      line: {pool: todo_items}
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{note}", color: yellow}}
    checker:
      kind: item
      collection: sticky_notes.notes
      where: {text: {op: matches, value: "(?s){note}.*{line}"}}

  - id: delete_note
    text:
      - 'Delete the sticky note "{note}". Leave the other notes where they are.'
      - 'I took care of "{note}", so that sticky note can go. Remove it from {app}.'
      - macos: 'Close the Stickies note "{note}" with File > Close so it is deleted, without keeping a copy.'
        windows: 'Open the Menu (...) on the "{note}" note in Sticky Notes and choose Delete note.'
        linux: 'Right-click the Xpad pad "{note}" and delete it.'
    slots:
      note: {pool: short_notes}
      other: {pool: short_notes, hidden: true}
    distinct: [[note, other]]
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{note}", color: yellow}}
      - {op: item, collection: sticky_notes.notes, value: {text: "{other}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: "{note}"}, present: false}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{other}"}}

  - id: checklist_note
    text:
      - 'Make one sticky note that lists {items.0}, {items.1} and {items.2}, each on its own line.'
      - 'Put a three-line list on a new note in {app}: {items.0}, {items.1}, {items.2}.'
    slots:
      items: {pool: sticky_trios}
    checker:
      kind: item
      collection: sticky_notes.notes
      where: {text: {op: matches, value: "(?s){items.0}.*{items.1}.*{items.2}"}}

  - id: phone_number_note
    text:
      - 'Put {person.first}''s number on a sticky note, written exactly as "{person.first}: {person.phone}".'
      - 'Stick a note on my screen that says "{person.first}: {person.phone}" so I can call {person.name} back.'
    slots:
      person: {pool: people}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: "{person.first}: {person.phone}"}}

  - id: appointment_note
    text:
      - 'Create a sticky note reading "{what}: {date.weekday}, {date.text}, {time.text}".'
      - 'So I do not miss the appointment, put a note in {app} that says exactly "{what}: {date.weekday}, {date.text}, {time.text}".'
    slots:
      what: {pool: appointments}
      date: {pool: dates}
      time: {pool: times}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: "{what}: {date.weekday}, {date.text}, {time.text}"}}

  - id: merge_notes
    text:
      - 'Combine two sticky notes: add the text "{second}" on a new line under "{first}" in the first note, then delete the "{second}" note.'
      - 'I have one note saying "{first}" and another saying "{second}". Merge them into the "{first}" note and get rid of the other one.'
    slots:
      first: {pool: short_notes}
      second: {pool: short_notes}
    distinct: [[first, second]]
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{first}", color: yellow}}
      - {op: item, collection: sticky_notes.notes, value: {text: "{second}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: {op: matches, value: "(?s){first}.*{second}"}}}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{second}"}, present: false}

  - id: save_as_text_file
    text:
      - macos: 'Save the text of the sticky note "{note}" to a file named {file} on the Desktop (File > Export Text in Stickies).'
        windows: 'Copy the text of the sticky note "{note}" into a new text file and save it on the Desktop as {file}.'
        linux: 'Copy the text of the Xpad pad "{note}" into a new text file and save it on the Desktop as {file}.'
      - 'I want the note "{note}" from {app} kept as a file too. Put its text in {file} on the Desktop.'
    slots:
      note: {pool: short_notes}
      file: {values: [reminder.txt, sticky.txt, note.txt, todo.txt]}
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{note}", color: yellow}}
    checker: {kind: file_content, path: "~/Desktop/{file}", contains: "{note}"}

  - id: note_from_file
    revision: 2
    text:
      - 'Open {file} from Documents and put its text on a new sticky note.'
      - 'Make a sticky note in {app} whose text is the sentence inside Documents/{file}.'
    slots:
      doc: {pool: text_docs}
      file: {derive: doc.name}
      body: {derive: doc.content}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "{body}\n"}
    checker: {kind: item, collection: sticky_notes.notes, where: {text: {op: contains, value: "{body}"}}}

  - id: delete_marked
    text:
      - 'Delete every sticky note that starts with "{marker}". Keep the rest.'
      - 'Clean up {app}: remove all the notes whose text begins with "{marker}" and leave the others.'
    slots:
      marker: {pool: done_markers}
      first: {pool: todo_items, hidden: true}
      second: {pool: todo_items, hidden: true}
      keep: {pool: short_notes, hidden: true}
    distinct: [[first, second]]
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{marker}: {first}", color: yellow}}
      - {op: item, collection: sticky_notes.notes, value: {text: "{marker}: {second}", color: green}}
      - {op: item, collection: sticky_notes.notes, value: {text: "{keep}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: {op: contains, value: "{first}"}}, present: false}
        - {kind: item, collection: sticky_notes.notes, where: {text: {op: contains, value: "{second}"}}, present: false}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{keep}"}}

  - id: recolor_all
    text:
      - 'Make every sticky note {color}.'
      - 'I want all my notes in {app} to be the same color: change each one to {color}.'
    slots:
      color: {pool: sticky_colors}
      first: {pool: short_notes, hidden: true}
      second: {pool: short_notes, hidden: true}
    distinct: [[first, second]]
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{first}", color: yellow}}
      - {op: item, collection: sticky_notes.notes, value: {text: "{second}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {color: {op: ne, value: "{color}"}}, present: false}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{first}"}}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{second}"}}

  - id: remove_line
    text:
      - 'On the sticky note listing {items.0}, {items.1} and {items.2}, delete the line "{items.1}" and keep the other two.'
      - '"{items.1}" is taken care of. Take that line off the note that lists {items.0}, {items.1}, {items.2}.'
    slots:
      items: {pool: sticky_trios}
    setup:
      - {op: item, collection: sticky_notes.notes, value: {text: "{items.0}\n{items.1}\n{items.2}", color: yellow}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: {op: matches, value: "(?s){items.0}.*{items.2}"}}}
        - {kind: item, collection: sticky_notes.notes, where: {text: {op: contains, value: "{items.1}"}}, present: false}

  - id: two_notes
    text:
      - 'Create two separate sticky notes: one saying "{first}" and one saying "{second}".'
      - 'I need two notes in {app}, not one: "{first}" on the first and "{second}" on the second.'
    slots:
      first: {pool: short_notes}
      second: {pool: short_notes}
    distinct: [[first, second]]
    checker:
      kind: all
      checks:
        - {kind: item, collection: sticky_notes.notes, where: {text: "{first}"}}
        - {kind: item, collection: sticky_notes.notes, where: {text: "{second}"}}
