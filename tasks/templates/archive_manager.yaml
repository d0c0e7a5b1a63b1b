# Row 29: Archive Utility / 7-Zip / Archive Manager (File Roller).
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                       files and folders on disk; extracting an archive writes its
#                               entries as files under the destination folder
#                               ('~/Documents/Invoices/invoice-1001.pdf'); 'trash:NAME' is an
#                               item in the Trash / Recycle Bin
#   archive_manager.archives    list of {path: str, format: str, entries: list of str,
#                               password: str or null}: every archive file on disk. format is
#                               the archive type by its extension (zip, 7z, tar, tar.gz,
#                               tar.xz, cpgz, cpio); entries are the member paths inside it,
#                               relative to the archive root ('website/index.html'; the files
#                               of a compressed folder sit under its name, 'Receipts/a.txt';
#                               folder entries are not listed); password
#                               is the one it is encrypted with (null: none). Creating,
#                               editing, moving or renaming an archive updates its item.
app: archive_manager

pools:
  am_file_pairs:
    - [Quarterly Report.docx, budget.xlsx]
    - [Resume.docx, Cover Letter.docx]
    - [lease.pdf, insurance-policy.pdf]
    - [Kickoff Deck.pptx, timesheet.xlsx]
    - [tax-return-2025.pdf, bank-statement-march.pdf]
    - [floor-plan.png, Project Proposal.docx]
  am_zip_names: [attachments, for-review, send-to-accountant, shared-files, documents-bundle]
  am_archives:
    - {file: invoices-2025.zip, stem: invoices-2025, dest: Invoices, entries: [invoice-1001.pdf, invoice-1002.pdf, invoice-1003.pdf]}
    - {file: wedding-photos.zip, stem: wedding-photos, dest: Wedding, entries: [IMG_0101.jpg, IMG_0102.jpg, IMG_0103.jpg]}
    - {file: fonts.zip, stem: fonts, dest: Fonts, entries: [Inter-Regular.ttf, Inter-Bold.ttf, OFL.txt]}
    - {file: project-files.zip, stem: project-files, dest: Project Apollo, entries: [brief.docx, timeline.xlsx, logo-draft.png]}
    - {file: photos-backup.zip, stem: photos-backup, dest: Photo Backup, entries: [beach-sunset.jpg, family-dinner.jpg, mountain-trail.jpg]}
    - {file: course-materials.zip, stem: course-materials, dest: School, entries: [syllabus.pdf, week1-slides.pptx, reading-list.txt]}
  am_tarballs:
    - {file: website.tar.gz, entries: [website/index.html, website/style.css, website/app.js]}
    - {file: source-code.tar.gz, entries: [source-code/main.py, source-code/README.md, source-code/requirements.txt]}
    - {file: blog-theme.tar.gz, entries: [blog-theme/theme.css, blog-theme/layout.html, blog-theme/LICENSE]}
    - {file: dataset-2026.tar.gz, entries: [dataset-2026/train.csv, dataset-2026/test.csv, dataset-2026/README.txt]}
    - {file: dotfiles.tar.gz, entries: [dotfiles/vimrc, dotfiles/bashrc, dotfiles/gitconfig]}
  am_locked:
    - {file: tax-documents.zip, dest: Taxes 2026, password: Maple-Rain-42, entries: [w2-2026.pdf, 1099-int.pdf, deductions.xlsx]}
    - {file: contracts-signed.zip, dest: Contracts, password: blue-harbor-7, entries: [contract-northwind.pdf, contract-fabrikam.pdf, nda-contoso.pdf]}
    - {file: payroll-january.zip, dest: Payroll, password: Quiet-Otter-19, entries: [payroll-summary.xlsx, payslips.pdf, hours.csv]}
    - {file: medical-records.zip, dest: Health, password: lemon-tree-88, entries: [lab-results.pdf, vaccination-card.pdf, insurance-card.png]}
    - {file: client-data.zip, dest: Client Work, password: North-Star-305, entries: [customers.csv, orders-2026.xlsx, readme.txt]}
  am_picks:
    - {file: project-files.zip, want: timeline.xlsx, others: [brief.docx, logo-draft.png]}
    - {file: invoices-2025.zip, want: invoice-1002.pdf, others: [invoice-1001.pdf, invoice-1003.pdf]}
    - {file: course-materials.zip, want: syllabus.pdf, others: [week1-slides.pptx, reading-list.txt]}
    - {file: fonts.zip, want: OFL.txt, others: [Inter-Regular.ttf, Inter-Bold.ttf]}
    - {file: wedding-photos.zip, want: IMG_0103.jpg, others: [IMG_0101.jpg, IMG_0102.jpg]}
    - {file: tax-documents.zip, want: deductions.xlsx, others: [w2-2026.pdf, 1099-int.pdf]}
  am_mixed:
    - {file: lisbon-trip.zip, label: JPEG photos, wanted: [tram-28.jpg, alfama-sunset.jpg], others: [itinerary.pdf, hotel-receipt.pdf], dest: Pictures/Lisbon Trip}
    - {file: brand-kit.zip, label: PNG images, wanted: [logo.png, banner.png], others: [brand-guide.pdf, colors.txt], dest: Pictures/Brand Kit}
    - {file: semester-2.zip, label: PDF handouts, wanted: [lecture-01.pdf, lecture-02.pdf], others: [notes.txt, grades.xlsx], dest: Documents/School}
    - {file: band-demo.zip, label: MP3 songs, wanted: [song-demo.mp3, intro-riff.mp3], others: [lyrics.txt, cover-art.png], dest: Music/Band Demo}
    - {file: client-review.zip, label: Word documents, wanted: [Project Proposal.docx, Meeting Minutes.docx], others: [budget.xlsx, logo-draft.png], dest: Documents/Client Work}
  am_type_sets:
    - {label: PDF files, name: all-pdfs, files: [invoice-1042.pdf, lease.pdf, menu.pdf], others: [beach-sunset.jpg, notes.txt]}
    - {label: JPEG photos, name: photos, files: [IMG_2041.jpg, IMG_3187.jpg, family-dinner.jpg], others: [receipt-0931.pdf, budget.xlsx]}
    - {label: Word documents, name: word-documents, files: [Resume.docx, Cover Letter.docx, Newsletter.docx], others: [IMG_2041.jpg, menu.pdf]}
    - {label: Excel spreadsheets, name: spreadsheets, files: [budget.xlsx, inventory.xlsx, timesheet.xlsx], others: [lease.pdf, notes.txt]}
  am_formats:
    - {macos: {label: ZIP, ext: zip}, windows: {label: 7z, ext: 7z}, linux: {label: tar.xz, ext: tar.xz}}
    - {macos: {label: cpgz, ext: cpgz}, windows: {label: zip, ext: zip}, linux: {label: 7z, ext: 7z}}
    - {macos: {label: cpio, ext: cpio}, windows: {label: tar, ext: tar}, linux: {label: tar.gz, ext: tar.gz}}
  am_inside_renames:
    - {file: project-files.zip, entries: [brief.docx, timeline.xlsx, logo-draft.png], old: logo-draft.png, new: logo-final.png, keep: [brief.docx, timeline.xlsx]}
    - {file: application.zip, entries: [Resume.docx, cv-scan.pdf, references.pdf], old: Resume.docx, new: Resume - Priya Raman.docx, keep: [cv-scan.pdf, references.pdf]}
    - {file: expense-report.zip, entries: [receipts.pdf, Book1.xlsx, notes.txt], old: Book1.xlsx, new: expenses-march.xlsx, keep: [receipts.pdf, notes.txt]}
    - {file: photos-for-print.zip, entries: [IMG_2041.jpg, IMG_3187.jpg, order.txt], old: order.txt, new: print-order.txt, keep: [IMG_2041.jpg, IMG_3187.jpg]}
    - {file: thesis-submission.zip, entries: [draft-final-v7.pdf, appendix.pdf, data.csv], old: draft-final-v7.pdf, new: thesis.pdf, keep: [appendix.pdf, data.csv]}
  am_extract_dests: [Unpacked, Extracted, From Downloads, Archive Contents]

templates:
  - id: zip_two_files
    text:
      - 'Create a ZIP archive named {name}.zip on the Desktop that contains {files.0} and {files.1} from Documents.'
      - macos: 'With Archive Utility, make a ZIP archive of {files.0} and {files.1} from Documents (File > Create Archive; set the archive format to ZIP in its settings), and leave it on the Desktop as {name}.zip.'
        windows: 'Select {files.0} and {files.1} in Documents in 7-Zip, click Add, choose the zip archive format, and save the archive on the Desktop as {name}.zip.'
        linux: 'In Archive Manager, create a new archive named {name}.zip on the Desktop and add {files.0} and {files.1} from Documents to it.'
      - 'I want to send {files.0} and {files.1} (both in my Documents folder) as one attachment. Put just those two in a single {name}.zip on my Desktop using {app}.'
    slots:
      files: {pool: am_file_pairs}
      name: {pool: am_zip_names}
    setup:
      - {op: file, path: "~/Documents/{files.0}", content: "{files.0}"}
      - {op: file, path: "~/Documents/{files.1}", content: "{files.1}"}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{name}.zip"}
        - kind: item
          collection: archive_manager.archives
          where: {path: "~/Desktop/{name}.zip", format: zip, entries: ["{files.0}", "{files.1}"]}

  - id: compress_folder_dated
    revision: 2
    text:
      - 'Compress the {folder} folder in Documents into a ZIP file named "{folder} {date.iso}.zip", saved in Documents.'
      - 'Before I reorganize it, make a dated ZIP backup of Documents/{folder} called "{folder} {date.iso}.zip" next to the folder, using {app}.'
    slots:
      folder: {pool: work_folders}
      date: {pool: dates}
    setup:
      - {op: file, path: "~/Documents/{folder}/summary.txt", content: "summary"}
      - {op: file, path: "~/Documents/{folder}/notes.txt", content: "notes"}
    checker:
      kind: all
      checks:
        - {kind: item, collection: archive_manager.archives, where: {path: "~/Documents/{folder} {date.iso}.zip", format: zip, entries: ["{folder}/summary.txt", "{folder}/notes.txt"]}}
        - {kind: file_exists, path: "~/Documents/{folder}/summary.txt"}
        - {kind: file_exists, path: "~/Documents/{folder}/notes.txt"}

  - id: compress_folder_format
    revision: 2
    text:
      - 'Compress the {folder} folder in Documents as a {fmt.label} archive named {folder}.{fmt.ext}, saved next to the folder.'
      - macos: 'In Archive Utility''s settings, set the archive format to {fmt.label}, then use File > Create Archive on the {folder} folder in Documents so you get {folder}.{fmt.ext} there.'
        windows: 'In 7-Zip, select the {folder} folder in Documents, click Add, set Archive format to {fmt.label} and create {folder}.{fmt.ext} next to the folder.'
        linux: 'Use Archive Manager to compress the {folder} folder from Documents into a {fmt.label} archive called {folder}.{fmt.ext}, also in Documents.'
    slots:
      folder: {pool: work_folders}
      fmt: {pool: am_formats}
    setup:
      - {op: file, path: "~/Documents/{folder}/summary.txt", content: "summary"}
    checker:
      kind: item
      collection: archive_manager.archives
      where: {path: "~/Documents/{folder}.{fmt.ext}", format: "{fmt.ext}", entries: ["{folder}/summary.txt"]}
    # The formats offered differ by app: Archive Utility makes ZIP, cpgz and cpio;
    # 7-Zip makes 7z, zip and tar; Archive Manager makes tar.xz, 7z, tar.gz and more.

  - id: zip_by_type
    text:
      - 'Put all the {t.label} from my {folder} folder into one archive called {t.name}.zip, in that same folder, and nothing else.'
      - 'Gather every one of the {t.label} in my {folder} folder into {t.name}.zip, saved in that folder, with {app}; leave the other files out of it.'
    slots:
      t: {pool: am_type_sets}
      folder: {values: [Downloads, Desktop, Documents]}
    setup:
      - {op: file, path: "~/{folder}/{t.files.0}", content: "{t.files.0}"}
      - {op: file, path: "~/{folder}/{t.files.1}", content: "{t.files.1}"}
      - {op: file, path: "~/{folder}/{t.files.2}", content: "{t.files.2}"}
      - {op: file, path: "~/{folder}/{t.others.0}", content: "{t.others.0}"}
      - {op: file, path: "~/{folder}/{t.others.1}", content: "{t.others.1}"}
    checker:
      kind: item
      collection: archive_manager.archives
      where: {path: "~/{folder}/{t.name}.zip", format: zip, entries: ["{t.files.0}", "{t.files.1}", "{t.files.2}"]}

  - id: archive_and_remove_originals
    text:
      - 'Archive {files.0} and {files.1} from the Desktop into Desktop/{name}.zip, then remove the two originals from the Desktop.'
      - macos: 'Make {name}.zip on the Desktop from {files.0} and {files.1} with Archive Utility (its "After archiving: move files to Trash" setting can clean up for you); afterwards only the archive should be left on the Desktop.'
        windows: 'Make {name}.zip on the Desktop from {files.0} and {files.1} with 7-Zip (its "Delete files after compression" option can clean up for you); afterwards only the archive should be left on the Desktop.'
        linux: 'Make {name}.zip on the Desktop from {files.0} and {files.1} with Archive Manager, then move the two original files to the Trash so only the archive is left on the Desktop.'
    slots:
      files: {pool: am_file_pairs}
      name: {pool: am_zip_names}
    setup:
      - {op: file, path: "~/Desktop/{files.0}", content: "{files.0}"}
      - {op: file, path: "~/Desktop/{files.1}", content: "{files.1}"}
    checker:
      kind: all
      checks:
        - kind: item
          collection: archive_manager.archives
          where: {path: "~/Desktop/{name}.zip", format: zip, entries: ["{files.0}", "{files.1}"]}
        - {kind: file_absent, path: "~/Desktop/{files.0}"}
        - {kind: file_absent, path: "~/Desktop/{files.1}"}

  - id: extract_to_folder
    text:
      - 'Extract {a.file} from Downloads into the folder Documents/{a.dest}, so its files sit directly in that folder.'
      - macos: 'Expand {a.file} (in Downloads) with Archive Utility and make sure its three files end up directly in Documents/{a.dest}.'
        windows: 'Open {a.file} from Downloads in 7-Zip, click Extract and set the destination to the {a.dest} folder in Documents.'
        linux: 'Open {a.file} from Downloads in Archive Manager, click Extract and choose the {a.dest} folder in Documents as the destination.'
      - 'The files inside {a.file} in my Downloads folder belong in Documents/{a.dest}. Unpack them there with {app}.'
    slots:
      a: {pool: am_archives}
    setup:
      - {op: folder, path: "~/Documents/{a.dest}"}
      - {op: file, path: "~/Downloads/{a.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{a.file}", format: zip, entries: "{a.entries}", password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.0}"}
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.1}"}
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.2}"}

  - id: extract_next_to_archive
    text:
      - 'Unzip {a.file} in Downloads into a new folder named "{a.stem}" next to the archive.'
      - macos: 'Double-click {a.file} in Downloads so Archive Utility expands it into a "{a.stem}" folder right there in Downloads.'
        windows: 'Use 7-Zip''s Extract to "{a.stem}\" on {a.file} in Downloads, so its files land in a {a.stem} folder beside the archive.'
        linux: 'Extract {a.file} in Downloads with Archive Manager into a new "{a.stem}" folder inside Downloads.'
    slots:
      a: {pool: am_archives}
    setup:
      - {op: file, path: "~/Downloads/{a.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{a.file}", format: zip, entries: "{a.entries}", password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Downloads/{a.stem}/{a.entries.0}"}
        - {kind: file_exists, path: "~/Downloads/{a.stem}/{a.entries.1}"}
        - {kind: file_exists, path: "~/Downloads/{a.stem}/{a.entries.2}"}

  - id: extract_tarball
    text:
      - 'Extract the tarball {t.file} from Downloads into my {dest} folder.'
      - macos: 'Expand {t.file} from Downloads with Archive Utility and put the folder it contains in {dest}.'
        windows: 'Open {t.file} from Downloads in 7-Zip, go into the .tar inside it, and extract its folder into {dest}.'
        linux: 'Open {t.file} from Downloads in Archive Manager and extract everything into {dest}.'
      - 'Someone sent me {t.file}; it is in Downloads. Unpack it with {app} so its folder ends up in {dest}.'
    slots:
      t: {pool: am_tarballs}
      dest: {values: [Documents, Desktop]}
    setup:
      - {op: file, path: "~/Downloads/{t.file}", content: "gzip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{t.file}", format: tar.gz, entries: "{t.entries}", password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/{dest}/{t.entries.0}"}
        - {kind: file_exists, path: "~/{dest}/{t.entries.1}"}
        - {kind: file_exists, path: "~/{dest}/{t.entries.2}"}

  - id: extract_password_protected
    text:
      - 'Extract the password-protected {a.file} from Downloads into Documents/{a.dest}. The password is {a.password}.'
      - '{a.file} in my Downloads folder is encrypted with the password "{a.password}". Unpack its files into the {a.dest} folder in Documents with {app}.'
    slots:
      a: {pool: am_locked}
    setup:
      - {op: folder, path: "~/Documents/{a.dest}"}
      - {op: file, path: "~/Downloads/{a.file}", content: "encrypted zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{a.file}", format: zip, entries: "{a.entries}", password: "{a.password}"}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.0}"}
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.1}"}
        - {kind: file_exists, path: "~/Documents/{a.dest}/{a.entries.2}"}

  - id: extract_single_file
    text:
      - 'I only need {p.want} from {p.file} in Downloads. Get just that file out onto the Desktop.'
      - 'Extract only {p.want} from the archive {p.file} (Downloads) to the Desktop; the other files in it should not go there.'
      - macos: 'Expand {p.file} from Downloads with Archive Utility and move only {p.want} to the Desktop.'
        windows: 'Open {p.file} from Downloads in 7-Zip, select only {p.want} and extract it to the Desktop.'
        linux: 'Open {p.file} from Downloads in Archive Manager, select only {p.want} and extract it to the Desktop.'
    slots:
      p: {pool: am_picks}
    setup:
      - {op: file, path: "~/Downloads/{p.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{p.file}", format: zip, entries: ["{p.want}", "{p.others.0}", "{p.others.1}"], password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{p.want}"}
        - {kind: file_absent, path: "~/Desktop/{p.others.0}"}
        - {kind: file_absent, path: "~/Desktop/{p.others.1}"}

  - id: extract_only_type
    text:
      - 'From {m.file} in Downloads, extract only the {m.label} into {m.dest}.'
      - 'I just want the {m.label} that are inside {m.file} (Downloads). Put them in {m.dest} with {app} and skip everything else in the archive.'
    slots:
      m: {pool: am_mixed}
    setup:
      - {op: file, path: "~/Downloads/{m.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{m.file}", format: zip, entries: ["{m.wanted.0}", "{m.wanted.1}", "{m.others.0}", "{m.others.1}"], password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/{m.dest}/{m.wanted.0}"}
        - {kind: file_exists, path: "~/{m.dest}/{m.wanted.1}"}
        - {kind: file_absent, path: "~/{m.dest}/{m.others.0}"}
        - {kind: file_absent, path: "~/{m.dest}/{m.others.1}"}

  - id: add_file_to_archive
    revision: 2
    text:
      - 'The archive {a.file} in Documents should also contain {new} from Documents, next to the files already inside it.'
      - macos: 'Documents/{a.file} needs {new} (also in Documents) inside it too. Archive Utility cannot edit archives, so expand it and re-create {a.file} from its three files plus {new}, all at its top level.'
        windows: 'Open {a.file} from Documents in 7-Zip and add {new} (also in Documents) to it.'
        linux: 'Open {a.file} from Documents in Archive Manager and add {new} (also in Documents) to it.'
      - 'I forgot to include {new} in {a.file}. Both are in my Documents folder; use {app} so the archive ends up with that file too.'
    slots:
      a: {pool: am_archives}
      new: {values: [README.txt, cover-note.txt, checklist.pdf, contact-sheet.pdf]}
    setup:
      - {op: file, path: "~/Documents/{new}", content: "{new}"}
      - {op: file, path: "~/Documents/{a.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Documents/{a.file}", format: zip, entries: "{a.entries}", password: null}}
    checker:
      kind: item
      collection: archive_manager.archives
      where: {path: "~/Documents/{a.file}", entries: ["{a.entries.0}", "{a.entries.1}", "{a.entries.2}", "{new}"]}

  - id: remove_file_from_archive
    text:
      - 'Delete {p.want} from inside the archive {p.file} in Documents, leaving its other files in place.'
      - macos: 'Take {p.want} out of Documents/{p.file}. Archive Utility cannot edit archives, so expand it and re-create {p.file} with only {p.others.0} and {p.others.1} at its top level.'
        windows: 'Open {p.file} from Documents in 7-Zip and delete {p.want} from the archive.'
        linux: 'Open {p.file} from Documents in Archive Manager and delete {p.want} from the archive.'
    slots:
      p: {pool: am_picks}
    setup:
      - {op: file, path: "~/Documents/{p.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Documents/{p.file}", format: zip, entries: ["{p.want}", "{p.others.0}", "{p.others.1}"], password: null}}
    checker:
      kind: item
      collection: archive_manager.archives
      where: {path: "~/Documents/{p.file}", entries: ["{p.others.0}", "{p.others.1}"]}

  - id: rename_inside_archive
    text:
      - 'Inside the archive {r.file} in Documents, rename {r.old} to "{r.new}". Keep the other files as they are.'
      - macos: 'In Documents/{r.file}, {r.old} should be called "{r.new}". Archive Utility cannot edit archives, so expand it, rename that file, and re-create {r.file} with the three files at its top level.'
        windows: 'Open {r.file} from Documents in 7-Zip, select {r.old}, press F2 and rename it "{r.new}" inside the archive.'
        linux: 'Open {r.file} from Documents in Archive Manager and rename {r.old} to "{r.new}" inside the archive.'
    slots:
      r: {pool: am_inside_renames}
    setup:
      - {op: file, path: "~/Documents/{r.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Documents/{r.file}", format: zip, entries: "{r.entries}", password: null}}
    checker:
      kind: item
      collection: archive_manager.archives
      where: {path: "~/Documents/{r.file}", entries: ["{r.keep.0}", "{r.keep.1}", "{r.new}"]}

  - id: extract_then_trash_archive
    text:
      - 'Extract {a.file} in Downloads into a "{a.stem}" folder there, then move the archive itself to the {os.trash}.'
      - macos: 'Set Archive Utility to move archives to the Trash after expanding, then expand {a.file} from Downloads into a {a.stem} folder in Downloads.'
        windows: 'Extract {a.file} from Downloads into a {a.stem} folder in Downloads with 7-Zip, then send the .zip file to the Recycle Bin.'
        linux: 'Extract {a.file} from Downloads into a {a.stem} folder in Downloads with Archive Manager, then move the .zip file to the Trash.'
    slots:
      a: {pool: am_archives}
    setup:
      - {op: file, path: "~/Downloads/{a.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{a.file}", format: zip, entries: "{a.entries}", password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Downloads/{a.stem}/{a.entries.0}"}
        - {kind: file_exists, path: "~/Downloads/{a.stem}/{a.entries.2}"}
        - {kind: file_absent, path: "~/Downloads/{a.file}"}
        - {kind: file_exists, path: "trash:{a.file}"}

  - id: extract_two_archives
    text:
      - 'Extract both {a.file} and {b.file} from Downloads into one folder, Documents/{dest}.'
      - 'Unpack {a.file} and then {b.file} (both in Downloads) with {app}; all of their files should end up together, directly in Documents/{dest}.'
    slots:
      a: {pool: am_archives}
      b: {pool: am_archives}
      dest: {pool: am_extract_dests}
    distinct: [[a, b]]
    setup:
      - {op: file, path: "~/Downloads/{a.file}", content: "zip archive"}
      - {op: file, path: "~/Downloads/{b.file}", content: "zip archive"}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{a.file}", format: zip, entries: "{a.entries}", password: null}}
      - {op: item, collection: archive_manager.archives, value: {path: "~/Downloads/{b.file}", format: zip, entries: "{b.entries}", password: null}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{dest}/{a.entries.0}"}
        - {kind: file_exists, path: "~/Documents/{dest}/{a.entries.2}"}
        - {kind: file_exists, path: "~/Documents/{dest}/{b.entries.0}"}
        - {kind: file_exists, path: "~/Documents/{dest}/{b.entries.2}"}
