# Row 32: Image Capture / Windows Scan / Document Scanner (simple-scan).
#
# A scanner with a flatbed and a document feeder is attached; a page (or a stack of
# pages in the feeder) is already loaded, so "scan" means the real scan of that paper.
# Image Capture and Document Scanner let the user name the file; Windows Scan names it
# itself, so Windows tasks that want a particular name ask for a rename in File Explorer.
# Color mode names differ: Image Capture's Kind "Color" / "Black & White", Windows Scan's
# Color mode "Color" / "Grayscale", and Document Scanner's scan type "Image" / "Text"
# (Text scans in gray).
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                          scans saved on disk ('~/Documents/lease-signed.pdf')
#   scanner.devices                list of {name}: the scanners the app can see
#   scanner.selected_device        str: the scanner the app will use
#   scanner.settings.resolution    int, dpi, of the next scan
#   scanner.settings.color_mode    str: color|grayscale
#   scanner.settings.source        str: flatbed|feeder
#   scanner.scans                  list of scans saved during the task, one per output file:
#                                  {format (pdf|jpeg|png), color_mode (color|grayscale),
#                                  resolution (int, dpi), pages (int), source (flatbed|feeder),
#                                  device (str)}
app: scanner

pools:
  scan_docs: [lease-signed, birth-certificate, insurance-card, warranty-card, school-form, medical-bill, permission-slip, utility-bill]
  scan_photos: [grandma-1968, wedding-1985, family-reunion, old-postcard, kids-drawing, baby-photo]
  scan_folders: [Documents, Desktop, Downloads]
  scan_filings:  # a scanned document and the new Documents folder it belongs in
    - {doc: lease-signed, folder: Apartment}
    - {doc: birth-certificate, folder: Family Records}
    - {doc: insurance-card, folder: Insurance}
    - {doc: warranty-card, folder: Warranties}
    - {doc: school-form, folder: School Forms}
    - {doc: medical-bill, folder: Medical}
    - {doc: permission-slip, folder: Kids School}
    - {doc: utility-bill, folder: Utilities}
  scanners: [Canon PIXMA TS6420, Epson EcoTank ET-2850, HP OfficeJet Pro 9015e, Brother MFC-L2710DW, Epson Perfection V39, Canon CanoScan LiDE 300]
  scan_dpis: [300, 600, 1200]
  feeder_pages: [2, 3, 4, 5]
  image_formats:
    - {ext: jpg, format: jpeg, label: JPEG}
    - {ext: png, format: png, label: PNG}
  color_modes:
    - {value: color, start: grayscale, label: {macos: Color, windows: Color, linux: Image}}
    - {value: grayscale, start: color, label: {macos: Black & White, windows: Grayscale, linux: Text}}
  two_sided_items:
    - {front: id-card-front, back: id-card-back, what: ID card}
    - {front: postcard-front, back: postcard-back, what: postcard}
    - {front: recipe-card-front, back: recipe-card-back, what: recipe card}
    - {front: check-front, back: check-back, what: check}
  tax_forms:
    - {label: W-2 form, file: w2-2026}
    - {label: 1099-INT form, file: 1099-int-2026}
    - {label: property tax bill, file: property-tax-2026}
    - {label: charity donation receipt, file: donation-receipt-2026}
    - {label: mortgage interest statement, file: mortgage-1098-2026}

templates:
  - id: scan_pdf_named
    text:
      - 'Scan the page that is on the scanner glass and save it as {doc}.pdf in my {folder} folder.'
      - macos: 'In Image Capture, set Scan To {folder}, Name "{doc}" and Format PDF, then scan the page on the flatbed.'
        windows: 'Scan the page on the flatbed with Windows Scan as a PDF into the {folder} folder, then rename the new file to {doc}.pdf in {os.file_manager}.'
        linux: 'Scan the page on the flatbed with Document Scanner, then save it as a PDF named {doc}.pdf in the {folder} folder.'
    slots:
      doc: {pool: scan_docs}
      folder: {pool: scan_folders}
    setup: &scanner_ready
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: color, source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/{folder}/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf}}

  - id: scan_receipt_dated
    text:
      - 'Scan the receipt on the flatbed to PDF and file it in Documents/Receipts as receipt-{date.iso}.pdf.'
      - 'I''m keeping receipts by date. Use {app} to scan the one on the glass and save it as receipt-{date.iso}.pdf in the Receipts folder inside Documents ({date.text} purchase).'
      - windows: 'Scan the receipt on the flatbed with Windows Scan as a PDF, saving it to Documents\Receipts, then rename the new file to receipt-{date.iso}.pdf in {os.file_manager}.'
        macos: 'In Image Capture, choose Documents/Receipts under Scan To, name the scan receipt-{date.iso}, pick the PDF format, and scan the receipt on the flatbed.'
        linux: 'Scan the receipt on the flatbed with Document Scanner and save it as receipt-{date.iso}.pdf in Documents/Receipts, choosing PDF as the file type.'
    slots:
      date: {pool: dates}
    setup:
      - {op: folder, path: "~/Documents/Receipts"}
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: color, source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/Receipts/receipt-{date.iso}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf}}

  - id: scan_grayscale
    text:
      - 'Scan the form on the flatbed in grayscale (no color) and save it as {doc}.pdf in Documents.'
      - macos: 'In Image Capture, set Kind to Black & White and Format to PDF, name the scan {doc}, send it to Documents, and scan the page on the glass.'
        windows: 'In Windows Scan, set Color mode to Grayscale and File type to PDF, scan the page on the glass into Documents, and rename the file to {doc}.pdf in {os.file_manager}.'
        linux: 'In Document Scanner, switch the scan type to Text (grayscale), scan the page on the glass, and save it as {doc}.pdf in Documents.'
    slots:
      doc: {pool: scan_docs}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf, color_mode: grayscale}}

  - id: scan_at_resolution
    text:
      - 'Scan the page on the flatbed at {dpi} dpi and save it as {doc}.pdf in Documents.'
      - macos: 'Set the Resolution in Image Capture to {dpi} dpi, then scan the page on the glass as a PDF named {doc} into Documents.'
        windows: 'Pick {dpi} in the Resolution (DPI) list of Windows Scan (under Show more), scan the page on the glass as a PDF into Documents, and rename it to {doc}.pdf in {os.file_manager}.'
        linux: 'Set the text resolution in Document Scanner''s Preferences to {dpi} dpi, scan the page on the glass, and save it as {doc}.pdf in Documents.'
      - 'The office wants a sharp {dpi} dpi scan of the page on the glass. Make it with {app} and save it to Documents as {doc}.pdf.'
    slots:
      doc: {pool: scan_docs}
      dpi: {pool: scan_dpis}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf, resolution: "{dpi}"}}

  - id: scan_photo_image
    text:
      - 'Scan the old photo on the glass in color and save it as a {fmt.label} image, {photo}.{fmt.ext}, in Pictures.'
      - macos: 'In Image Capture, set Kind to Color, Format to {fmt.label}, Name to "{photo}" and Scan To Pictures, then scan the photo on the flatbed.'
        windows: 'In Windows Scan, choose Color mode Color and File type {fmt.label}, scan the photo on the flatbed into Pictures, and rename it to {photo}.{fmt.ext} in {os.file_manager}.'
        linux: 'In Document Scanner, switch the scan type to Image, scan the photo on the flatbed, and save it in Pictures as {photo}.{fmt.ext} ({fmt.label} file type).'
    slots:
      photo: {pool: scan_photos}
      fmt: {pool: image_formats}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Pictures/{photo}.{fmt.ext}"}
        - {kind: item, collection: scanner.scans, where: {format: "{fmt.format}", color_mode: color}}

  - id: feeder_multipage_pdf
    text:
      - 'There are {pages} pages in the document feeder. Scan all of them into a single PDF named {doc}.pdf in Documents.'
      - macos: 'In Image Capture, switch the scanner to Document Feeder, pick Format PDF with "Combine into single document" on, name it {doc}, and scan the {pages} pages in the feeder into Documents.'
        windows: 'In Windows Scan, set Source to Feeder and File type to PDF, scan the {pages} pages in the feeder into Documents, and rename the PDF to {doc}.pdf in {os.file_manager}.'
        linux: 'In Document Scanner, choose All Pages From Feeder, scan the {pages} pages waiting there, and save them together as {doc}.pdf in Documents.'
    slots:
      doc: {pool: scan_docs}
      pages: {pool: feeder_pages}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf, pages: "{pages}", source: feeder}}

  - id: scan_with_device
    text:
      - 'Use the {device} (not the HP DeskJet) to scan the page on its glass, and save it as {doc}.pdf on the Desktop.'
      - macos: 'Select {device} in the Image Capture sidebar, set Scan To Desktop, Name "{doc}" and Format PDF, and scan the page on its flatbed.'
        windows: 'Choose {device} in the Scanner list of Windows Scan, scan the page on its flatbed as a PDF to the Desktop, and rename it to {doc}.pdf in {os.file_manager}.'
        linux: 'Pick the {device} as the scanner in Document Scanner, scan the page on its flatbed, and save it as {doc}.pdf on the Desktop.'
    slots:
      doc: {pool: scan_docs}
      device: {pool: scanners}
    setup:
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}, {name: "{device}"}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: color, source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf, device: "{device}"}}

  - id: scan_offer_letter
    text:
      - '{person.first} needs the signed offer letter back. Scan it (it''s on the flatbed) and save it to Documents as {person.last}-offer-letter.pdf.'
      - 'Scan the signed offer letter from {person.company} that is on the glass, and save the PDF in Documents under the name {person.last}-offer-letter.pdf so I can email it to {person.name}.'
    slots:
      person: {pool: people}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{person.last}-offer-letter.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf}}

  - id: set_resolution
    text:
      - 'Change the scan resolution in {app} to {dpi} dpi; don''t scan anything yet.'
      - macos: 'Open the details in Image Capture (Show Details) and set Resolution to {dpi} dpi for the next scan.'
        windows: 'In Windows Scan, click Show more and set Resolution (DPI) to {dpi} for the next scan.'
        linux: 'In Document Scanner''s Preferences, set the text resolution to {dpi} dpi for the next scan.'
    slots:
      dpi: {pool: scan_dpis}
    setup: *scanner_ready
    checker: {kind: state, path: scanner.settings.resolution, value: "{dpi}"}

  - id: choose_scanner_and_mode
    text:
      - 'Set {app} up for my next scan: use the {device} and switch to {mode.value} scanning. Don''t scan yet.'
      - macos: 'In Image Capture, select {device} in the sidebar and set Kind to {mode.label}; I''ll scan later.'
        windows: 'In Windows Scan, pick {device} as the scanner and set Color mode to {mode.label}; I''ll scan later.'
        linux: 'In Document Scanner, pick {device} as the scanner and set the scan type to {mode.label}; I''ll scan later.'
    slots:
      device: {pool: scanners}
      mode: {pool: color_modes}
    setup:
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}, {name: "{device}"}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: "{mode.start}", source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: state, path: scanner.selected_device, value: "{device}"}
        - {kind: state, path: scanner.settings.color_mode, value: "{mode.value}"}

  - id: use_document_feeder
    text:
      - 'I''m about to scan a stack of pages. Switch the {device} in {app} from the flatbed to the document feeder, but don''t start scanning.'
      - macos: 'Select {device} in Image Capture and change the scan mode from Flatbed to Document Feeder. Don''t scan yet.'
        windows: 'Select {device} in Windows Scan and change Source to Feeder. Don''t scan yet.'
        linux: 'Pick {device} as the scanner in Document Scanner and set the Scan button''s menu to All Pages From Feeder. Don''t scan yet.'
    slots:
      device: {pool: scanners}
    setup:
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}, {name: "{device}"}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: color, source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: state, path: scanner.selected_device, value: "{device}"}
        - {kind: state, path: scanner.settings.source, value: feeder}

  - id: scan_into_new_folder
    revision: 2
    text:
      - 'Make a new folder called "{newfolder}" in Documents and scan the page on the glass into it as {doc}.pdf.'
      - macos: 'In Image Capture, use Scan To > Other to create the folder Documents/{newfolder}, then scan the page on the flatbed into it as a PDF named {doc}.'
        windows: 'In Windows Scan, use "Save file to" to create and pick the folder Documents\{newfolder}, scan the page as a PDF, and rename the file to {doc}.pdf.'
        linux: 'Scan the page on the flatbed with Document Scanner and, in the save dialog, create the folder Documents/{newfolder} and save the scan there as {doc}.pdf.'
    slots:
      filing: {pool: scan_filings}
      doc: {derive: filing.doc}
      newfolder: {derive: filing.folder}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{newfolder}/{doc}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf}}

  - id: scan_both_sides_separately
    text:
      - 'Scan both sides of the {card.what} as JPEG images: the front as {card.front}.jpg, then flip it and scan the back as {card.back}.jpg, both in the {folder} folder.'
      - 'I need the front and back of my {card.what} as two pictures. Scan the front side first and save it to {folder} as {card.front}.jpg; then turn it over and save {card.back}.jpg there too.'
    slots:
      card: {pool: two_sided_items}
      folder: {pool: scan_folders}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/{folder}/{card.front}.jpg"}
        - {kind: file_exists, path: "~/{folder}/{card.back}.jpg"}
        - {kind: item, collection: scanner.scans, where: {format: jpeg}, count: 2}

  - id: scan_tax_form
    text:
      - 'Scan my {form.label} (on the flatbed) in grayscale at 300 dpi and save it as {form.file}.pdf in Documents/Taxes 2026.'
      - 'Tax season: put a 300 dpi black-and-white PDF of the {form.label} that''s on the scanner into the Taxes 2026 folder in Documents, named {form.file}.pdf.'
    slots:
      form: {pool: tax_forms}
    setup:
      - {op: folder, path: "~/Documents/Taxes 2026"}
      - {op: state, path: scanner.devices, value: [{name: HP DeskJet 2755e}]}
      - {op: state, path: scanner.selected_device, value: HP DeskJet 2755e}
      - {op: state, path: scanner.settings, value: {resolution: 150, color_mode: color, source: flatbed}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/Taxes 2026/{form.file}.pdf"}
        - {kind: item, collection: scanner.scans, where: {format: pdf, color_mode: grayscale, resolution: 300}}

  - id: archive_photo_high_res
    text:
      - 'I''m archiving family photos. Scan the print on the glass in color at {dpi} dpi and save it as {photo}.jpg in Pictures.'
      - macos: 'In Image Capture, set Kind to Color, Resolution to {dpi} dpi and Format to JPEG, name the scan {photo}, and scan the print into Pictures.'
        windows: 'In Windows Scan, set Color mode to Color, Resolution to {dpi} and File type to JPEG, scan the print into Pictures, and rename it to {photo}.jpg in {os.file_manager}.'
        linux: 'In Document Scanner, set the image resolution in Preferences to {dpi} dpi, scan the print as an Image, and save it as {photo}.jpg in Pictures.'
    slots:
      photo: {pool: scan_photos}
      dpi: {pool: scan_dpis}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Pictures/{photo}.jpg"}
        - {kind: item, collection: scanner.scans, where: {format: jpeg, color_mode: color, resolution: "{dpi}"}}

  - id: scan_portrait_for_person
    text:
      - 'Scan the printed photo of {person.first} that''s on the glass and save it on the Desktop as {person.first}-portrait.jpg, in color.'
      - '{person.name} asked for a digital copy of their old portrait. Scan it in color with {app} and put it on my Desktop as {person.first}-portrait.jpg.'
    slots:
      person: {pool: people}
    setup: *scanner_ready
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{person.first}-portrait.jpg"}
        - {kind: item, collection: scanner.scans, where: {format: jpeg, color_mode: color}}
