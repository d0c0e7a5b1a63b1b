# Pools that must not be combined independently in one template: their values have to
# tell one story, so they come from one record of a coherent pool instead
# (tasks/pools/records.yaml: mails, note_pages, text_docs, filed_documents). A template
# breaks a rule when its sampled slots draw from two or more of the rule's groups.
# `cua-bench tasks validate` and the tests run every rule (cua_bench/tasks/coherence_lint.py).
rules:
  - id: mail-subject-text
    message: "a mail's subject and its text (body, reply) come from one `mails` record"
    groups:
      - [email_subjects]
      - [sentences, short_notes, todo_items]
  - id: mail-subject-attachment
    message: "a mail's subject and its attachment come from one `mails` record"
    groups:
      - [email_subjects]
      - [pdf_files, doc_files, sheet_files, image_files, archive_files, txt_files]
  - id: mail-subject-folder
    message: "the folder a mail is filed in fits its subject: use the `mails` record's folder"
    groups:
      - [email_subjects]
      - [mail_folders]
  - id: note-title-body
    message: "a note's title and its text come from one `note_pages` record"
    groups:
      - [headings]
      - [sentences, short_notes, todo_items]
  - id: note-folder
    message: "the folder a note belongs in fits the note: use the `note_pages` record's folder"
    groups:
      - [headings, sentences]
      - [folder_names]
  - id: file-name-content
    message: "a file's name and its content come from one `text_docs` record"
    groups:
      - [txt_files, doc_files, pdf_files, sheet_files]
      - [sentences, short_notes, todo_items, headings]
  - id: file-folder
    message: "a document and the folder it is filed in come from one record (`filed_documents`)"
    groups:
      - [pdf_files, doc_files, image_files, sheet_files, scan_docs]
      - [work_folders, new_folder_names]
