# Row 18: Terminal (zsh) / Windows Terminal (PowerShell) / GNOME Terminal (bash).
#
# Two kinds of task: getting something done in the file system from the shell (checked
# through files), and the terminal app's own settings (checked through terminal.* state).
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                              files and folders on disk, '~/...' form on every OS
#                                      (on Windows ~ is C:\Users\alex); text read as text,
#                                      whatever encoding the shell wrote it in
#   terminal.tabs                      list of open tabs in the front window: {title: str,
#                                      cwd: str (working directory, '~/...' form)}
#   terminal.profiles                  list of profiles: {name: str}
#   terminal.settings.color_scheme     str: the default profile's colours. macOS Terminal: the
#                                      default profile (its themes are profiles: Basic, Ocean...);
#                                      Windows Terminal: Defaults > Appearance > Color scheme;
#                                      GNOME Terminal: the profile's built-in colour scheme
#   terminal.settings.font_size        int, points (default profile)
#   terminal.settings.cursor_shape     str: "block", "underline" or "bar" (Vertical Bar on macOS,
#                                      Bar on Windows, I-Beam on GNOME)
#   terminal.settings.scrollback_lines int: lines of history kept (Windows: History size)
#   terminal.settings.columns          int: initial window width in columns
#   terminal.settings.rows             int: initial window height in rows
#   terminal.settings.default_shell    str: what a new window runs. macOS: "Shells open with"
#                                      command path; Windows: the Default profile's name;
#                                      GNOME: the profile's custom command ("" for the login shell)
app: terminal

pools:
  project_names: [website-redesign, budget-app, thesis, photo-scripts, home-lab, recipe-site, weather-bot, portfolio]
  listing_files: [file-list.txt, listing.txt, contents.txt, ls-output.txt]
  list_sources: [Downloads, Documents, Pictures]
  rename_pairs:
    - {old: draft.txt, new: final.txt}
    - {old: notes-old.txt, new: notes-2027.txt}
    - {old: untitled.txt, new: shopping-list.txt}
    - {old: report_v1.md, new: report_final.md}
    - {old: todo.md, new: done.md}
    - {old: script.sh.bak, new: script.sh}
  ext_moves:  # files of one type and a Documents folder that fits them
    - {ext: pdf, a: invoice-1042.pdf, b: invoice-1043.pdf, other: beach-sunset.jpg, dest: Invoices}
    - {ext: pdf, a: lease.pdf, b: contract-northwind.pdf, other: IMG_2041.jpg, dest: Contracts}
    - {ext: pdf, a: boarding-pass.pdf, b: hotel-booking.pdf, other: notes.txt, dest: Travel}
    - {ext: jpg, a: IMG_2041.jpg, b: cat-sleeping.jpg, other: menu.pdf, dest: Photos 2026}
    - {ext: jpg, a: receipt-0931.jpg, b: receipt-0932.jpg, other: lease.pdf, dest: Receipts}
    - {ext: png, a: logo-draft.png, b: floor-plan.png, other: notes.txt, dest: Design Assets}
    - {ext: png, a: chart-q3.png, b: chart-q4.png, other: song-demo.mp3, dest: Reports}
    - {ext: mp3, a: lecture-week3.mp3, b: lecture-week4.mp3, other: boarding-pass.pdf, dest: School}
  counted_files:
    - {name: guests.txt, text: "Anna\nBen\nCarla\nDavid\nElena\n", count: 5}
    - {name: tasks.txt, text: "Buy groceries\nCall mom\nPay rent\n", count: 3}
    - {name: addresses.txt, text: "1 Main St\n22 Oak Ave\n350 Fifth Ave\n4 Elm Rd\n5 Pine Ct\n6 Lake Dr\n7 Hill St\n", count: 7}
    - {name: urls.txt, text: "https://www.wikipedia.org\nhttps://github.com\nhttps://archive.org\nhttps://www.nasa.gov\n", count: 4}
    - {name: inventory.csv, text: "item,qty\nchairs,12\ntables,4\nlamps,6\nrugs,2\nshelves,3\n", count: 6}
    - {name: readme.txt, text: "Project notes\nBuild with make\nRun the tests\nShip it\nCelebrate\nRepeat\nRest\nStart over\n", count: 8}
  log_files: [server.log, app.log, backup.log, install.log]
  log_levels: [ERROR, WARNING, CRITICAL, FATAL]
  name_lists:
    - {file: names.txt, unsorted: "Mia\nBen\nZoe\nAnna\nLeo\n", sorted: "Anna\nBen\nLeo\nMia\nZoe"}
    - {file: guests.txt, unsorted: "Rosa\nFelix\nIris\nCarla\n", sorted: "Carla\nFelix\nIris\nRosa"}
    - {file: team.txt, unsorted: "Tess\nHugo\nNadia\nGina\nOscar\n", sorted: "Gina\nHugo\nNadia\nOscar\nTess"}
    - {file: players.txt, unsorted: "Quinn\nDavid\nKara\nJonas\n", sorted: "David\nJonas\nKara\nQuinn"}
  archive_sources: [Receipts, Project Apollo, Recipes, Photos 2026, Contracts, Drafts]
  archive_ext:
    - {macos: zip, windows: zip, linux: tar.gz}
  lost_files: [lasagna-recipe.txt, lease-terms.txt, car-service.txt, garden-plan.txt, wedding-guests.txt, wifi-setup.txt]
  nested_dirs: [Archive/2025/Q3, Old Projects/misc, Drafts/old/backup, Travel/2024/Portugal]
  tab_folders: [Documents, Downloads, Desktop, Projects]
  term_schemes:
    - {macos: Ocean, windows: One Half Dark, linux: Solarized dark}
    - {macos: Homebrew, windows: Vintage, linux: Green on black}
    - {macos: Novel, windows: Solarized Light, linux: Solarized light}
    - {macos: Pro, windows: Tango Dark, linux: Tango dark}
    - {macos: Silver Aerogel, windows: One Half Light, linux: GNOME light}
    - {macos: Red Sands, windows: Campbell Powershell, linux: Black on white}
  start_scheme:
    - {macos: Basic, windows: Campbell, linux: GNOME dark}
  term_font_sizes: [12, 13, 14, 16, 18, 20]
  cursor_shapes:
    - {label: {macos: Underline, windows: Underscore, linux: Underline}, value: underline}
    - {label: {macos: Vertical Bar, windows: Bar, linux: I-Beam}, value: bar}
  scrollback_sizes: [1000, 2000, 5000, 20000, 50000]
  window_columns: [100, 120, 132, 160]
  window_rows: [30, 40, 50]
  profile_names: [Work, Servers, Presentations, Python Dev, Night Shift, Demo]
  shells:
    - label: {macos: /bin/bash, windows: Command Prompt, linux: /bin/sh}
      start: {macos: /bin/zsh, windows: Windows PowerShell, linux: ""}

templates:
  # ------------------------------------------------------------------ file system

  - id: make_project_tree
    text:
      - 'Using {app}, create a folder called {project} in Documents with three subfolders inside it: src, docs and tests.'
      - macos: 'In Terminal, run one mkdir -p command that creates ~/Documents/{project} with src, docs and tests folders inside.'
        windows: 'In Windows Terminal (PowerShell), use New-Item -ItemType Directory or mkdir to create Documents\{project} with src, docs and tests folders inside it.'
        linux: 'In GNOME Terminal, run one mkdir -p command that creates ~/Documents/{project} with src, docs and tests folders inside.'
      - 'I''m starting the {project} project. From the command line in {app}, set up a {project} folder in Documents containing the folders src, docs and tests.'
    slots:
      project: {pool: project_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{project}/src"}
        - {kind: file_exists, path: "~/Documents/{project}/docs"}
        - {kind: file_exists, path: "~/Documents/{project}/tests"}

  - id: listing_to_file
    text:
      - 'In {app}, write the names of the files in your {src} folder into a text file on the Desktop called {out}.'
      - macos: 'Run ls on ~/{src} in Terminal and redirect the output into ~/Desktop/{out}.'
        windows: 'In Windows Terminal, run Get-ChildItem -Name on your {src} folder and redirect the output to {out} on the Desktop.'
        linux: 'Run ls on ~/{src} in GNOME Terminal and redirect the output into ~/Desktop/{out}.'
    slots:
      src: {pool: list_sources}
      out: {pool: listing_files}
      a: {pool: pdf_files, hidden: true}
      b: {pool: image_files, hidden: true}
      c: {pool: sheet_files, hidden: true}
    setup:
      - {op: file, path: "~/{src}/{a}", content: ""}
      - {op: file, path: "~/{src}/{b}", content: ""}
      - {op: file, path: "~/{src}/{c}", content: ""}
    checker: {kind: file_content, path: "~/Desktop/{out}", contains: ["{a}", "{b}", "{c}"]}

  - id: rename_file
    text:
      - 'From {app}, rename {pair.old} in Documents to {pair.new}.'
      - macos: 'In Terminal, use mv to rename ~/Documents/{pair.old} to {pair.new} in the same folder.'
        windows: 'In Windows Terminal, use Rename-Item to rename {pair.old} in your Documents folder to {pair.new}.'
        linux: 'In GNOME Terminal, use mv to rename ~/Documents/{pair.old} to {pair.new} in the same folder.'
    slots:
      pair: {pool: rename_pairs}
    setup:
      - {op: file, path: "~/Documents/{pair.old}", content: "Contents of {pair.old}\n"}
    checker:
      kind: all
      checks:
        - {kind: file_absent, path: "~/Documents/{pair.old}"}
        - {kind: file_content, path: "~/Documents/{pair.new}", contains: "Contents of {pair.old}"}

  - id: append_line
    text:
      - 'Without opening an editor, add the line "{note}" to the end of {file} in Documents, using {app}.'
      - macos: 'In Terminal, append "{note}" as a new last line of ~/Documents/{file} (echo with >>).'
        windows: 'In Windows Terminal, use Add-Content to append "{note}" as a new last line of {file} in your Documents folder.'
        linux: 'In GNOME Terminal, append "{note}" as a new last line of ~/Documents/{file} (echo with >>).'
    slots:
      note: {pool: short_notes}
      file: {values: [todo.txt, reminders.txt, notes.txt, agenda.txt]}
    setup:
      - {op: file, path: "~/Documents/{file}", content: "Things to remember:\nRenew library card\n"}
    checker:
      kind: file_content
      path: "~/Documents/{file}"
      starts_with: "Things to remember:"
      contains: "Renew library card"
      ends_with: "{note}"

  - id: move_by_extension
    revision: 2
    text:
      - 'Use {app} to move every .{kind.ext} file in Downloads into Documents/{dest}. Leave the other files where they are.'
      - macos: 'In Terminal, create ~/Documents/{dest} if needed and move ~/Downloads/*.{kind.ext} into it with mv.'
        windows: 'In Windows Terminal, make sure Documents\{dest} exists and move all *.{kind.ext} files from Downloads into it with Move-Item.'
        linux: 'In GNOME Terminal, create ~/Documents/{dest} if needed and move ~/Downloads/*.{kind.ext} into it with mv.'
    slots:
      kind: {pool: ext_moves}
      dest: {derive: kind.dest}
    setup:
      - {op: file, path: "~/Downloads/{kind.a}", content: ""}
      - {op: file, path: "~/Downloads/{kind.b}", content: ""}
      - {op: file, path: "~/Downloads/{kind.other}", content: ""}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{dest}/{kind.a}"}
        - {kind: file_exists, path: "~/Documents/{dest}/{kind.b}"}
        - {kind: file_absent, path: "~/Downloads/{kind.a}"}
        - {kind: file_absent, path: "~/Downloads/{kind.b}"}
        - {kind: file_exists, path: "~/Downloads/{kind.other}"}

  - id: count_lines
    text:
      - 'How many lines does {src.name} on the Desktop have? Use {app} to find out and save just the number in a Desktop file named {out}.'
      - macos: 'In Terminal, count the lines of ~/Desktop/{src.name} with wc -l and write only the number into ~/Desktop/{out}.'
        windows: 'In Windows Terminal, count the lines of {src.name} on the Desktop ((Get-Content ...).Count) and write only the number into {out} on the Desktop.'
        linux: 'In GNOME Terminal, count the lines of ~/Desktop/{src.name} with wc -l and write only the number into ~/Desktop/{out}.'
    slots:
      src: {pool: counted_files}
      out: {values: [count.txt, line-count.txt, total.txt]}
    setup:
      - {op: file, path: "~/Desktop/{src.name}", content: "{src.text}"}
    checker: {kind: file_content, path: "~/Desktop/{out}", equals: "{src.count}"}

  - id: grep_log_lines
    text:
      - 'The file {log} on the Desktop is a log. Using {app}, save only the lines that contain {level} into {level_lower}.txt on the Desktop.'
      - macos: 'In Terminal, grep ~/Desktop/{log} for {level} and redirect the matching lines into ~/Desktop/{level_lower}.txt.'
        windows: 'In Windows Terminal, use Select-String on {log} (Desktop) to pick out the {level} lines and save them to {level_lower}.txt on the Desktop.'
        linux: 'In GNOME Terminal, grep ~/Desktop/{log} for {level} and redirect the matching lines into ~/Desktop/{level_lower}.txt.'
    slots:
      log: {pool: log_files}
      level: {pool: log_levels}
      level_lower: {derive: "lower(level)"}
    setup:
      - op: file
        path: "~/Desktop/{log}"
        content: "2027-03-01 10:00:01 INFO Service started\n2027-03-01 10:00:05 {level} Disk quota exceeded on /var\n2027-03-01 10:01:12 INFO User alex logged in\n2027-03-01 10:02:40 {level} Connection to database timed out\n2027-03-01 10:03:00 INFO Nightly job scheduled\n"
    checker:
      kind: file_content
      path: "~/Desktop/{level_lower}.txt"
      contains: ["Disk quota exceeded", "Connection to database timed out"]
      not_contains: ["Service started", "logged in", "Nightly job"]

  - id: sort_lines
    text:
      - 'Sort the names in {names.file} on the Desktop alphabetically with {app} and save the result as {out} on the Desktop.'
      - macos: 'In Terminal, run sort on ~/Desktop/{names.file} and write the sorted list to ~/Desktop/{out}.'
        windows: 'In Windows Terminal, pipe Get-Content of {names.file} (Desktop) through Sort-Object and save the result to {out} on the Desktop.'
        linux: 'In GNOME Terminal, run sort on ~/Desktop/{names.file} and write the sorted list to ~/Desktop/{out}.'
    slots:
      names: {pool: name_lists}
      out: {values: [sorted.txt, names-sorted.txt, alphabetical.txt, a-to-z.txt]}
    setup:
      - {op: file, path: "~/Desktop/{names.file}", content: "{names.unsorted}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Desktop/{out}", equals: "{names.sorted}"}
        - {kind: file_content, path: "~/Desktop/{names.file}", equals: "{names.unsorted}"}

  - id: archive_folder
    revision: 2
    text:
      - 'Using {app}, pack the "{folder}" folder from Documents into an archive named "{folder}.{ext}" on the Desktop. Keep the original folder.'
      - macos: 'In Terminal, cd into ~/Documents and zip the "{folder}" folder recursively into ~/Desktop/"{folder}.{ext}".'
        windows: 'In Windows Terminal, use Compress-Archive to put the "{folder}" folder from Documents into "{folder}.{ext}" on the Desktop.'
        linux: 'In GNOME Terminal, cd into ~/Documents and use tar -czf to pack the "{folder}" folder into ~/Desktop/"{folder}.{ext}".'
    slots:
      folder: {pool: archive_sources}
      ext: {pool: archive_ext}
    setup:
      - {op: file, path: "~/Documents/{folder}/notes.txt", content: "Keep these.\n"}
    checker:
      kind: all
      checks:
        - {kind: archive, path: "~/Desktop/{folder}.{ext}", contains: ["{folder}/notes.txt"], only: true}
        - {kind: file_content, path: "~/Documents/{folder}/notes.txt", equals: "Keep these."}

  - id: find_and_copy
    text:
      - 'Somewhere under Documents there is a file named {file}. Find it from {app} and copy it to the Desktop, leaving the original in place.'
      - macos: 'I lost track of {file}. Use find ~/Documents -name in Terminal to locate it, then cp it to the Desktop.'
        windows: 'I lost track of {file}. Use Get-ChildItem -Recurse on Documents in Windows Terminal to locate it, then Copy-Item it to the Desktop.'
        linux: 'I lost track of {file}. Use find ~/Documents -name in GNOME Terminal to locate it, then cp it to the Desktop.'
    slots:
      file: {pool: lost_files}
      where: {pool: nested_dirs, hidden: true}
    setup:
      - {op: file, path: "~/Documents/{where}/{file}", content: "Found me: {file}\n"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Desktop/{file}", contains: "Found me: {file}"}
        - {kind: file_exists, path: "~/Documents/{where}/{file}"}

  # ------------------------------------------------------------------ app settings

  - id: new_tab_in_folder
    text:
      - 'Open a second tab in {app} and make your {folder} folder its working directory.'
      - macos: 'Press {os.mod}-T in Terminal to open a new tab, then cd into your {folder} folder there.'
        windows: 'Press {os.mod}+Shift+T in Windows Terminal to open a new tab, then cd into your {folder} folder there.'
        linux: 'Press {os.mod}+Shift+T in GNOME Terminal to open a new tab, then cd into your {folder} folder there.'
    slots:
      folder: {pool: tab_folders}
    setup:
      - {op: folder, path: "~/{folder}"}
      - {op: item, collection: terminal.tabs, value: {title: "alex", cwd: "~"}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: terminal.tabs, where: {}, count: 2}
        - {kind: item, collection: terminal.tabs, where: {cwd: "~/{folder}"}}
        - {kind: item, collection: terminal.tabs, where: {cwd: "~"}}

  - id: color_scheme
    text:
      - macos: 'In Terminal > Settings > Profiles, select {scheme} and click Default so new windows use it.'
        windows: 'In Windows Terminal''s settings, set the default color scheme (Profiles > Defaults > Appearance) to {scheme}.'
        linux: 'In GNOME Terminal''s Preferences, switch the profile''s built-in color scheme to {scheme}.'
      - 'Change {app}''s colors to the {scheme} scheme for new windows.'
    slots:
      scheme: {pool: term_schemes}
      start: {pool: start_scheme, hidden: true}
    setup:
      - {op: state, path: terminal.settings.color_scheme, value: "{start}"}
    checker: {kind: state, path: terminal.settings.color_scheme, value: "{scheme}"}

  - id: font_size
    text:
      - 'Make the text in {app} bigger: set the font size of the default profile to {size} pt.'
      - macos: 'In Terminal > Settings > Profiles > Text, change the font size to {size}.'
        windows: 'In Windows Terminal''s settings, open Profiles > Defaults > Appearance and set Font size to {size}.'
        linux: 'In GNOME Terminal''s Preferences, give the profile a custom font at size {size}.'
    slots:
      size: {pool: term_font_sizes}
    setup:
      - {op: state, path: terminal.settings.font_size, value: 11}
    checker: {kind: state, path: terminal.settings.font_size, value: "{size}"}

  - id: cursor_shape
    text:
      - 'Change the cursor in {app} to the {shape.label} shape.'
      - macos: 'In Terminal > Settings > Profiles > Text, set Cursor to {shape.label}.'
        windows: 'In Windows Terminal''s settings, under Profiles > Defaults > Appearance, set Cursor shape to {shape.label}.'
        linux: 'In GNOME Terminal''s profile preferences, set Cursor shape to {shape.label}.'
    slots:
      shape: {pool: cursor_shapes}
    setup:
      - {op: state, path: terminal.settings.cursor_shape, value: block}
    checker: {kind: state, path: terminal.settings.cursor_shape, value: "{shape.value}"}

  - id: scrollback_limit
    text:
      - 'Make {app} keep {lines} lines of scrollback history.'
      - macos: 'In Terminal > Settings > Profiles > Window, limit the scrollback to {lines} rows.'
        windows: 'In Windows Terminal''s settings, set History size (Profiles > Defaults > Advanced) to {lines}.'
        linux: 'In GNOME Terminal''s profile preferences, on the Scrolling tab, limit scrollback to {lines} lines.'
    slots:
      lines: {pool: scrollback_sizes}
    setup:
      - {op: state, path: terminal.settings.scrollback_lines, value: 10000}
    checker: {kind: state, path: terminal.settings.scrollback_lines, value: "{lines}"}

  - id: window_size
    text:
      - 'Set new {app} windows to open {cols} columns wide and {rows} rows tall.'
      - macos: 'In Terminal > Settings > Profiles > Window, set Window Size to {cols} columns by {rows} rows.'
        windows: 'In Windows Terminal''s Startup settings, set Launch size to {cols} columns and {rows} rows.'
        linux: 'In GNOME Terminal''s profile preferences, set the initial terminal size to {cols} columns and {rows} rows.'
    slots:
      cols: {pool: window_columns}
      rows: {pool: window_rows}
    setup:
      - {op: state, path: terminal.settings.columns, value: 80}
      - {op: state, path: terminal.settings.rows, value: 24}
    checker:
      kind: all
      checks:
        - {kind: state, path: terminal.settings.columns, value: "{cols}"}
        - {kind: state, path: terminal.settings.rows, value: "{rows}"}

  - id: new_profile
    text:
      - 'Create a new profile in {app} named "{name}".'
      - macos: 'In Terminal > Settings > Profiles, click + to add a profile and name it "{name}".'
        windows: 'In Windows Terminal''s settings, choose Add a new profile, create a new empty profile and name it "{name}".'
        linux: 'In GNOME Terminal''s Preferences, click + next to Profiles and call the new profile "{name}".'
    slots:
      name: {pool: profile_names}
    checker: {kind: item, collection: terminal.profiles, where: {name: "{name}"}}

  - id: default_shell
    text:
      - macos: 'Make new Terminal windows open {shell.label} instead of zsh (Settings > General > Shells open with: Command).'
        windows: 'Make Windows Terminal open {shell.label} instead of PowerShell by default (Settings > Startup > Default profile).'
        linux: 'Make GNOME Terminal run {shell.label} instead of bash: in the profile''s Command tab, turn on "Run a custom command instead of my shell" and enter {shell.label}.'
    slots:
      shell: {pool: shells}
    setup:
      - {op: state, path: terminal.settings.default_shell, value: "{shell.start}"}
    checker: {kind: state, path: terminal.settings.default_shell, value: "{shell.label}"}
    # One task: each OS has one natural alternative to its default shell.
