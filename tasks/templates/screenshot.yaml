# Row 22: Screenshot (Shift-Command-5) / Snipping Tool / GNOME Screenshot.
#
# State the checkers and setups use (the simulated desktop does not run Screenshot: a
# real environment implements this contract, as said per field):
#   files                        saved screenshots ('~/Desktop/bug-report.png'); a capture
#                                written over an existing file replaces its content
#   screenshot.captures          list of {mode: str, window: str or null, delay: int,
#                                path: str or null, clipboard: bool, area: str or null,
#                                popup: str or null}: every capture taken.
#                                mode is screen (entire screen), window (one window) or
#                                selection (a dragged rectangle); window is the app id of the
#                                captured window ('calculator'); delay the timer in seconds;
#                                path the file the capture was first saved to (null when it
#                                was only copied); clipboard whether it went to the clipboard
#                                area: for a selection, the id of the named screen area
#                                (`sc_areas`) its rectangle covers, null when it covers
#                                none or for other modes. The environment finds the
#                                rectangle (the tool's own record, or the capture's pixels
#                                located in a full-screen frame grabbed at capture time)
#                                and names the area it contains whole while being at most
#                                4 times that area's size: menubar_clock is the clock's
#                                box (from the accessibility tree), front_title_bar the
#                                frontmost window's title bar (from the window manager),
#                                top_left_quarter the screen's top-left quarter, and
#                                center_square any roughly square selection (sides within
#                                a ratio of 1.5) at most a third of the screen's height on
#                                a side that contains the screen's centre
#                                popup: the id of the transient surface (`sc_popups`) open
#                                when the capture was taken (after its timer), null when
#                                none; the environment reads it from the accessibility
#                                tree / window list at that moment
#   screenshot.save_location     str: folder captures are saved to (Screenshot's Options >
#                                Save to; Snipping Tool's Screenshots folder setting; the
#                                folder GNOME Screenshot's Save dialog offers, i.e. the one it
#                                last saved to)
#   screenshot.delay             int: the timer setting in seconds, 0 for none (Screenshot's
#                                Options > Timer; Snipping Tool's delay; GNOME Screenshot's
#                                "Grab after a delay of")
#   web_browser.active_tab.url   the browser's front tab, as tasks/templates/web_browser.yaml
#                                defines it (browser_window_capture: the site captured)
app: screenshot

pools:
  sc_windows:
    - {id: calculator, slug: calculator, name: {macos: Calculator, windows: Calculator, linux: GNOME Calculator}}
    - {id: text_editor, slug: text-editor, name: {macos: TextEdit, windows: Notepad, linux: GNOME Text Editor}}
    - {id: system_settings, slug: settings, name: {macos: System Settings, windows: Settings, linux: GNOME Settings}}
    - {id: calendar, slug: calendar, name: {macos: Calendar, windows: Outlook Calendar, linux: GNOME Calendar}}
    - {id: file_manager, slug: files-window, name: {macos: Finder, windows: File Explorer, linux: Files}}
    - {id: weather, slug: weather, name: {macos: Weather, windows: Weather, linux: GNOME Weather}}
  sc_names: [bug-report, error-dialog, meeting-slide, setup-step-1, for-support, weekly-status]
  sc_folders: [Desktop, Documents, Pictures]
  sc_areas:  # a named screen area and how the instruction says it (see the header's `area`)
    - {id: menubar_clock, text: {macos: the clock in the menu bar, windows: the clock on the taskbar, linux: the clock in the top bar}}
    - {id: top_left_quarter, text: the top-left quarter of the screen}
    - {id: front_title_bar, text: the title bar of the frontmost window}
    - {id: center_square, text: a small square in the middle of the screen}
  sc_popups:  # a transient surface and how the instruction says it (see the header's `popup`)
    - {id: desktop_menu, text: {macos: the menu you get by Control-clicking the desktop, windows: the menu you get by right-clicking the desktop, linux: the menu you get by right-clicking the desktop}}
    - {id: launcher, text: {macos: Launchpad, windows: the Start menu, linux: the Activities overview}}
    - {id: clock_panel, text: {macos: Notification Center, windows: the calendar flyout from the taskbar clock, linux: the calendar menu from the top bar clock}}
  sc_timers:
    - {phrase: wait 5 seconds before each capture, n: 5, start: 0}
    - {phrase: wait 10 seconds before each capture, n: 10, start: 0}
    - {phrase: "take captures immediately, with no timer", n: 0, start: 10}
    - {phrase: take captures immediately instead of after a 5-second delay, n: 0, start: 5}
  sc_locations: [Documents, Documents/Screenshots, Pictures/Work Screenshots, Desktop/Captures]
  sc_default_location:
    - {macos: "~/Desktop", windows: "~/Pictures/Screenshots", linux: "~/Pictures"}
  sc_new_folders: [Bug Reports, Tutorial Images, Receipts, Slides, Support Tickets]
  sc_web_names: [homepage, web-capture, site-preview, for-slides]
  sc_old_shots:
    - {folder: Documents/Manual, file: step-2.png}
    - {folder: Documents/Manual, file: settings-page.png}
    - {folder: Desktop, file: current-setup.png}
    - {folder: Pictures, file: app-window.png}

templates:
  - id: full_screen_save
    text:
      - 'Take a screenshot of the entire screen and save it as {name}.png in the {folder} folder.'
      - macos: 'Press Shift-{os.mod}-5, choose Capture Entire Screen, then rename the new screenshot to {name}.png and put it in your {folder} folder.'
        windows: 'In Snipping Tool, pick Full screen mode, take a new snip, and save it with {os.mod}+S as {name}.png in your {folder} folder.'
        linux: 'In GNOME Screenshot, choose Grab the whole screen, take the screenshot, and save it as {name}.png in your {folder} folder.'
      - 'I need a picture of everything on my screen right now. Use {app} and save it in {folder} as {name}.png.'
    slots:
      name: {pool: sc_names}
      folder: {pool: sc_folders}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/{folder}/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: screen}}

  - id: window_save
    text:
      - 'Open {w.name} and take a screenshot of just its window. Save it on the Desktop as {w.slug}.png.'
      - macos: 'With {w.name} open, press Shift-{os.mod}-5, choose Capture Selected Window, click the {w.name} window, and rename the screenshot to {w.slug}.png on the Desktop.'
        windows: 'With {w.name} open, use Snipping Tool in Window mode to snip only the {w.name} window, then save it to the Desktop as {w.slug}.png.'
        linux: 'With {w.name} focused, use GNOME Screenshot''s Grab the current window, and save the result to the Desktop as {w.slug}.png.'
    slots:
      w: {pool: sc_windows}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{w.slug}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: "{w.id}"}}

  - id: selection_save
    revision: 2
    text:
      - 'Take a screenshot of only {area.text}, by dragging a rectangle around it, and save it as {name}.png in Pictures.'
      - macos: 'Press Shift-{os.mod}-4, drag around {area.text}, then rename the screenshot {name}.png and move it to Pictures.'
        windows: 'Use Snipping Tool''s Rectangle mode to capture just {area.text}, and save it in Pictures as {name}.png.'
        linux: 'Use GNOME Screenshot''s Select area to grab to capture just {area.text}, and save it in Pictures as {name}.png.'
    slots:
      area: {pool: sc_areas}
      name: {pool: sc_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Pictures/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: selection, area: "{area.id}"}}

  - id: delayed_full_screen
    text:
      - 'Take a full-screen screenshot with a {n}-second timer and save it as {name}.png on the Desktop.'
      - macos: 'In the Screenshot toolbar (Shift-{os.mod}-5), set Options > Timer to {n} seconds, capture the entire screen, and rename the file to {name}.png on the Desktop.'
        windows: 'In Snipping Tool, set the delay to {n} seconds, take a Full screen snip, and save it on the Desktop as {name}.png.'
        linux: 'In GNOME Screenshot, grab the whole screen after a delay of {n} seconds and save it on the Desktop as {name}.png.'
    slots:
      n: {values: [5, 10]}
      name: {pool: sc_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: screen, delay: "{n}"}}

  - id: delayed_window
    text:
      - 'Capture the {w.name} window with a {n}-second delay, and save it as {w.slug}-delayed.png in Documents.'
      - 'I need a few seconds to arrange {w.name} before the shot. Take a screenshot of just that window with a {n}-second timer in {app} and save it to Documents as {w.slug}-delayed.png.'
    slots:
      w: {pool: sc_windows}
      n: {values: [5, 10]}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{w.slug}-delayed.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: "{w.id}", delay: "{n}"}}

  - id: set_timer
    text:
      - 'Change {app}''s timer setting so it will {t.phrase}.'
      - macos: 'In the Screenshot toolbar''s Options menu, set the Timer so it will {t.phrase}.'
        windows: 'In Snipping Tool, change the delay setting so it will {t.phrase}.'
        linux: 'In GNOME Screenshot, change the delay so it will {t.phrase}.'
    slots:
      t: {pool: sc_timers}
    setup:
      - {op: state, path: screenshot.delay, value: "{t.start}"}
    checker: {kind: state, path: screenshot.delay, value: "{t.n}"}

  - id: set_save_location
    text:
      - macos: 'Make new screenshots save to {folder} instead of the Desktop: in the Screenshot toolbar, choose Options > Other Location and pick that folder.'
        windows: 'In Snipping Tool''s settings, change the Screenshots folder to {folder}.'
        linux: 'Take a screenshot with GNOME Screenshot and save it in {folder}, so that the app offers {folder} for saving from now on.'
      - 'From now on I want my screenshots to go to {folder}. Change where {app} saves them.'
    slots:
      folder: {pool: sc_locations}
      start: {pool: sc_default_location, hidden: true}
    setup:
      - {op: folder, path: "~/{folder}"}
      - {op: state, path: screenshot.save_location, value: "{start}"}
    checker: {kind: state, path: screenshot.save_location, value: "~/{folder}"}

  - id: save_location_then_capture
    text:
      - 'Set {app} to save new captures in {folder}, then take one screenshot of the whole screen so it lands there.'
      - 'Switch the screenshot folder to {folder} and test it with a full-screen capture in {app}.'
    slots:
      folder: {pool: sc_locations}
      start: {pool: sc_default_location, hidden: true}
    setup:
      - {op: folder, path: "~/{folder}"}
      - {op: state, path: screenshot.save_location, value: "{start}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: screenshot.save_location, value: "~/{folder}"}
        - {kind: item, collection: screenshot.captures, where: {mode: screen, path: {op: contains, value: "~/{folder}/"}}}

  - id: window_to_clipboard
    text:
      - 'Copy a screenshot of the {w.name} window to the clipboard so I can paste it into a chat; there is no need to save a file.'
      - macos: 'Open {w.name}, press Control-Shift-{os.mod}-4, then press Space and click the {w.name} window to copy a picture of it to the clipboard.'
        windows: 'Open {w.name}, snip just its window with Snipping Tool''s Window mode, and make sure the snip is on the clipboard.'
        linux: 'Open {w.name}, grab the current window with GNOME Screenshot, and choose Copy to Clipboard instead of saving.'
    slots:
      w: {pool: sc_windows}
    checker: {kind: item, collection: screenshot.captures, where: {mode: window, window: "{w.id}", clipboard: true}}

  - id: selection_to_clipboard
    revision: 2
    text:
      - 'Grab a screenshot of just {area.text} and copy it to the clipboard, without saving a file.'
      - 'I want to paste a picture of {area.text} into an email. Capture only that part of the screen with {app} and put it on the clipboard.'
    slots:
      area: {pool: sc_areas}
    checker: {kind: item, collection: screenshot.captures, where: {mode: selection, area: "{area.id}", clipboard: true}}

  - id: capture_into_new_folder
    text:
      - 'Create a folder named "{folder}" in Pictures, then take a full-screen screenshot and save it there as {name}.png.'
      - 'Use {app} to save a screenshot of the whole screen as Pictures/{folder}/{name}.png; make the {folder} folder first if it is not there.'
    slots:
      folder: {pool: sc_new_folders}
      name: {pool: sc_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Pictures/{folder}/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: screen}}

  - id: capture_popup_with_delay
    revision: 2
    text:
      - 'Take a full-screen screenshot while {popup.text} is open. Set a {n}-second timer so there is time to open it, and save the result on the Desktop as {name}.png.'
      - 'I need a screenshot of {popup.text}, which closes as soon as I click anything. Use {app} with a {n}-second delay, open it during the countdown, and save the capture to the Desktop as {name}.png.'
    slots:
      popup: {pool: sc_popups}
      n: {values: [5, 10]}
      name: {pool: sc_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: screen, delay: "{n}", popup: "{popup.id}"}}
    # A delayed full-screen capture taken while the popup was open.

  - id: browser_window_capture
    revision: 2
    text:
      - 'Open {site.name} ({site.url}) in {apps.web_browser} and save a screenshot of just the browser window as {name}.png in Pictures.'
      - 'I want to put {site.name} on a slide. Load {site.url} in {apps.web_browser}, capture only that window with {app}, and save it to Pictures as {name}.png.'
    slots:
      site: {pool: websites}
      name: {pool: sc_web_names}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Pictures/{name}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: web_browser}}
        - {kind: state, path: web_browser.active_tab.url, op: contains, value: "{site.domain}"}

  - id: two_window_captures
    text:
      - 'Take two window screenshots: one of {a.name} saved as {a.slug}.png and one of {b.name} saved as {b.slug}.png, both on the Desktop.'
      - 'For my how-to guide I need separate pictures of the {a.name} window and the {b.name} window. Capture each one with {app} and save them on the Desktop as {a.slug}.png and {b.slug}.png.'
    slots:
      a: {pool: sc_windows}
      b: {pool: sc_windows}
    distinct: [[a, b]]
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Desktop/{a.slug}.png"}
        - {kind: file_exists, path: "~/Desktop/{b.slug}.png"}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: "{a.id}"}}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: "{b.id}"}}

  - id: replace_old_screenshot
    text:
      - 'The screenshot {shot.folder}/{shot.file} is out of date. Take a new screenshot of the {w.name} window and save it over that file, with the same name.'
      - 'Replace {shot.file} in {shot.folder} with a fresh capture of the {w.name} window, taken with {app}. Keep the file name unchanged.'
    slots:
      shot: {pool: sc_old_shots}
      w: {pool: sc_windows}
    setup:
      - {op: file, path: "~/{shot.folder}/{shot.file}", content: "OUTDATED SCREENSHOT"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{shot.folder}/{shot.file}", not_contains: "OUTDATED SCREENSHOT"}
        - {kind: item, collection: screenshot.captures, where: {mode: window, window: "{w.id}"}}

  - id: screen_to_clipboard
    text:
      - macos: 'Copy a picture of the whole screen to the clipboard with Control-Shift-{os.mod}-3, without saving a file, so I can paste it into {paste_into}.'
        windows: 'Take a Full screen snip with Snipping Tool and leave it on the clipboard so I can paste it into {paste_into}.'
        linux: 'Grab the whole screen with GNOME Screenshot and choose Copy to Clipboard, so I can paste it into {paste_into}.'
      - 'I''m about to paste a screenshot of my entire screen into {paste_into}. Put one on the clipboard with {app}.'
    slots:
      paste_into: {values: [an email, a chat message, a support ticket, my notes, a slide]}
    checker: {kind: item, collection: screenshot.captures, where: {mode: screen, clipboard: true}}
