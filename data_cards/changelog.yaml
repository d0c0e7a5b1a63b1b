# What changed in each generator version: the "What changed" section of the data card
# (cua_bench/splits/card.py renders the entry of the build's generator_version).
#
#   summary    lines every build of that version shows
#   templates  THE LIST OF TEMPLATE CHANGES: one line per changed template,
#              "<app>.<template>": what changed (its checker, phrasings, slot pools, ...)
#
# The card's table of changed templates is built from the build itself: every template
# with a revision above 1 or with tasks the split pin table pins, and how many of its
# tasks changed; the line given here fills its "what changed" column ("-" without one).
# Add a line here when you bump a template's revision.
"1.1":
  summary:
    - >-
      Templates carry a `revision`. A template whose text, setup or checker changes is
      bumped to a new revision, which enters the logical task id from revision 2 on: its
      tasks get new ids, and every other task keeps its id (revision 1 hashes as in 1.0).
    - >-
      Splits stay put across generator versions. The committed split pin table
      (`tasks/split_pins.yaml`, written by `cua-bench tasks pin-splits` against the
      committed snapshot of generator 1.0, `tasks/history/generator-1.0.jsonl.gz`) maps
      each changed task to the 1.0 task it replaces (same app, template and draw
      position); `build-splits` assigns it in that task's place, so every unchanged task
      keeps its 1.0 split and each changed task takes its predecessor's. Split sizes stay
      20/20/20 per app.
    - >-
      Tasks that mean what they say. Checkers that accepted a state where the task was not
      done now check it (archive contents, the log and level a filter names, "leave the
      others as they are", the area, popup, site or password an instruction names);
      phrasings of one template no longer contradict each other, and the simulated
      desktop's menus have the menu paths instructions quote; values that belong together
      are drawn together from coherent record pools (a mail's subject, body and
      attachment; a note's title and text; a file's name and content; a document and the
      folder it is filed in). Lints keep each rule (`cua-bench tasks validate`).
  templates:
    archive_manager.add_file_to_archive: phrasings no longer contradict each other (one asked
      to update the archive, another said Archive Utility cannot edit archives)
    archive_manager.compress_folder_dated: the archive item must list the folder's files
    archive_manager.compress_folder_format: the archive item must list the folder's files
    audio_settings.device_output_volume: '''leave the other devices as they are'' is set up and
      checked'
    audio_settings.mute_output_device: mute and volume are checked separately ('do not change
      its volume')
    file_manager.compress_folder: checker reads the archive's members (the folder's files and
      nothing else), not only that the .zip exists
    file_manager.find_and_move: the buried file's subfolder fits it
    file_manager.move_file: a document is moved into a folder that fits it (boarding-pass.pdf
      no longer goes into Recipes)
    mail.compose_send: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.delete_message: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.flag_message: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.forward: 'subject, body, reply, attachment and folder come from one coherent mail record
      (they were drawn independently: ''Password reset instructions'' with ''Check tire pressure'');
      the seeded message''s body is the record''s'
    mail.mark_unread: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.move_to_folder: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.reply: 'subject, body, reply, attachment and folder come from one coherent mail record
      (they were drawn independently: ''Password reset instructions'' with ''Check tire pressure'');
      the seeded message''s body is the record''s'
    mail.reply_all: 'subject, body, reply, attachment and folder come from one coherent mail record
      (they were drawn independently: ''Password reset instructions'' with ''Check tire pressure'');
      the seeded message''s body is the record''s'
    mail.save_attachment: 'subject, body, reply, attachment and folder come from one coherent
      mail record (they were drawn independently: ''Password reset instructions'' with ''Check
      tire pressure''); the seeded message''s body is the record''s'
    mail.save_draft: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    mail.send_with_cc: 'subject, body, reply, attachment and folder come from one coherent mail
      record (they were drawn independently: ''Password reset instructions'' with ''Check tire
      pressure''); the seeded message''s body is the record''s'
    music.set_volume: '''leave the system volume alone'' is set up and checked'
    notes.append_line: a note's title, body, extra line and folder come from one coherent record
    notes.delete_note: a note's title, body, extra line and folder come from one coherent record
    notes.empty_folder: a note's title, body, extra line and folder come from one coherent record
    notes.export_note: a note's title, body, extra line and folder come from one coherent record
    notes.find_and_move: the tagged note's title, word and folder come from one record
    notes.list_note: a list's heading fits its items (coherent records)
    notes.move_note: a note's title, body, extra line and folder come from one coherent record
    notes.new_note: a note's title, body, extra line and folder come from one coherent record
    notes.note_from_file: the file's name matches the text inside it
    notes.note_in_folder: a note's title, body, extra line and folder come from one coherent record
    notes.rename_folder: a note's title, body, extra line and folder come from one coherent record
    notes.rename_note: a note's title, body, extra line and folder come from one coherent record
    notes.replace_text: the note's title and text tell one story; the whole replaced text is checked
      exactly
    photos.delete_photo: '''leave the other photos alone'' is checked'
    photos.favorite_photo: '''leave the other photos as they are'' is checked (the other photos,
      all their fields, and the count)'
    scanner.scan_into_new_folder: the scanned document fits the folder it is filed in (no birth
      certificate into Old Resumes)
    screenshot.browser_window_capture: the site the instruction names must be the browser's active
      tab
    screenshot.capture_popup_with_delay: the popup the instruction names is checked
    screenshot.selection_save: the area the instruction names is checked (captures record the
      named area their rectangle covers)
    screenshot.selection_to_clipboard: the area the instruction names is checked
    sticky_notes.note_from_file: the file's name matches the text inside it
    system_logs.errors_from_source: the log and the Critical level the instruction names are checked
    system_logs.errors_only: the log the instruction names is set up and checked
    system_logs.filter_by_source: the log the instruction names (Event Viewer's System log) is
      set up and checked
    system_logs.search_messages: the log the instruction names is set up and checked
    system_settings.add_user: the password the instruction gives is checked
    terminal.archive_folder: checker reads the archive's members, not only that the archive exists;
      the original is checked unchanged
    terminal.move_by_extension: the extension fits the destination folder (no .jpg into Invoices)
    text_editor.close_without_saving: a file's name, content and heading come from one coherent
      record
    text_editor.copy_file_contents: a file's name, content and heading come from one coherent
      record
    text_editor.new_file_with_sentence: a file's name, content and heading come from one coherent
      record
    text_editor.prepend_heading: a file's name, content and heading come from one coherent record
    text_editor.replace_word: the file's name and text tell one story; the whole replaced text
      is checked exactly
    text_editor.save_unsaved_document: a file's name, content and heading come from one coherent
      record
    text_editor.status_bar: one state key per feature (ruler, status_bar, line_numbers) instead
      of one key meaning a different thing per OS; the sim's menus match the quoted paths (TextEdit
      Format > Text > Show Ruler, Notepad View > Status bar)
    weather.trip_date_city: the dates decide which city is right (two trips; the earlier trip's
      city saved, the later one's not)
