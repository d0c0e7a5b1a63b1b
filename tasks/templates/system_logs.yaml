# Row 30: Console / Event Viewer / Logs (GNOME Logs).
#
# How each app narrows the list: Console's search field (a "process:" token filters by
# process; plain text searches messages) and its Errors and Faults filter; Event
# Viewer's Filter Current Log (Event level, Event sources) on Windows Logs > System or
# Application, and Find for text; GNOME Logs' search, whose field menu can be set to
# Process Name, and its Important category (errors and worse). Exports: Event Viewer's
# Save Filtered Log File As (Text or CSV), GNOME Logs' Export button, and on macOS the
# selected Console messages copied into a TextEdit file.
#
# State the checkers and setups use (entries are set up per task; their times are on
# Monday 4 January 2027, the environment's first day):
#   system.logs.entries            list of {time: 'YYYY-MM-DD HH:MM:SS', level: critical |
#                                  error | warning | info, source, message, log:
#                                  application | system | security}; `source` is the
#                                  process (Console, Logs) or the event source (Event
#                                  Viewer)
#   system_logs.view.search        str: text in the search field (Event Viewer: the text
#                                  last looked for with Find); '' when none
#   system_logs.view.source_filter str: process / event source the list is limited to;
#                                  '' when none
#   system_logs.view.log           str: the log the list shows: Event Viewer's Windows Logs >
#                                  application | system | security; all on Console and
#                                  Logs, which list every log together
#   system_logs.view.levels        list of str: levels the list is limited to, [] for
#                                  all (Console Errors and Faults = [critical, error];
#                                  GNOME Logs Important = [critical, error])
#   files                          exported logs and answer files ('~/Documents/a.txt')
app: system_logs

pools:
  log_sources:
    - label: Bluetooth
      proc: {macos: bluetoothd, windows: BTHUSB, linux: bluetoothd}
      error: "Failed to connect to device: page timeout"
      error2: "Link key missing for paired keyboard"
      warn: "Device did not respond to inquiry"
      info: "Controller powered on"
      word: page timeout
    - label: Wi-Fi
      proc: {macos: airportd, windows: WLAN-AutoConfig, linux: NetworkManager}
      error: "Association with access point rejected: wrong passphrase"
      error2: "DHCP lease request failed on interface en0"
      warn: "Signal strength dropped below threshold"
      info: "Joined network HomeNet-5G"
      word: wrong passphrase
    - label: software updates
      proc: {macos: softwareupdated, windows: WindowsUpdateClient, linux: packagekitd}
      error: "Installation failure: package signature could not be verified"
      error2: "Download of update interrupted: server closed connection"
      warn: "Update postponed: on battery power"
      info: "Update check completed"
      word: signature
    - label: time synchronization
      proc: {macos: timed, windows: Time-Service, linux: systemd-timesyncd}
      error: "Time server time.example.org unreachable"
      error2: "Clock adjustment rejected: offset too large"
      warn: "Clock drift of 2.4 seconds detected"
      info: "Synchronized with time server"
      word: unreachable
    - label: power management
      proc: {macos: powerd, windows: Kernel-Power, linux: systemd-logind}
      error: "System did not wake from sleep cleanly"
      error2: "Sleep request vetoed by a running process"
      warn: "Battery level low: 9 percent"
      info: "Lid closed, entering sleep"
      word: wake from sleep
    - label: name resolution (DNS)
      proc: {macos: mDNSResponder, windows: DNS Client Events, linux: systemd-resolved}
      error: "Name resolution for intranet.example.com failed: no servers could be reached"
      error2: "DNSSEC validation failed for updates.example.org"
      warn: "Using degraded feature set UDP for DNS server 192.168.1.1"
      info: "Switched to DNS server 192.168.1.1"
      word: no servers could be reached
  crash_apps:
    - {label: Slack, key: slack, proc: {macos: Slack, windows: slack.exe, linux: slack}}
    - {label: Spotify, key: spotify, proc: {macos: Spotify, windows: Spotify.exe, linux: spotify}}
    - {label: Zoom, key: zoom, proc: {macos: zoom.us, windows: Zoom.exe, linux: zoom}}
    - {label: Blender, key: blender, proc: {macos: Blender, windows: blender.exe, linux: blender}}
    - {label: OBS Studio, key: obs, proc: {macos: OBS, windows: obs64.exe, linux: obs}}
    - {label: Discord, key: discord, proc: {macos: Discord, windows: Discord.exe, linux: Discord}}
  crash_formats:
    - macos: {src: ReportCrash, log: application, pre: "Saved crash report for ", post: "[4521] (EXC_BAD_ACCESS)"}
      windows: {src: Application Error, log: application, pre: "Faulting application name: ", post: ", version: 4.41.105.0"}
      linux: {src: systemd-coredump, log: system, pre: "Process 4521 (", post: ") of user 1000 dumped core."}
  login_formats:
    - macos: {src: loginwindow, fail: "Authentication failed for user ", ok: "Login succeeded for user "}
      windows: {src: Microsoft Windows security auditing., fail: "An account failed to log on. Account Name: ", ok: "An account was successfully logged on. Account Name: "}
      linux: {src: gdm-password, fail: "pam_unix(gdm-password:auth): authentication failure; user=", ok: "pam_unix(gdm-password:session): session opened for user "}
  search_words: [timed out, permission denied, disk full, certificate, authentication, battery]
  export_files: [filtered-log.txt, log-export.txt, for-support.txt, source-log.txt]
  answer_files: [answer.txt, log-notes.txt, findings.txt, for-it.txt]
  login_users: [maria, james, aisha, tomasz, priya, lukas]
  levels2: [error, warning]

templates:
  - id: filter_by_source
    revision: 2
    text:
      - macos: 'In Console, limit the message list to the process {src.proc} (type "{src.proc}" in the search field and pick Process).'
        windows: 'In Event Viewer, open Windows Logs > System and use Filter Current Log to show only events from the source {src.proc}.'
        linux: 'In Logs, set the search to Process Name and filter for {src.proc} so only its messages are listed.'
      - 'I only care about {src.label} messages right now. Filter {app} to show just the entries from {src.proc}.'
    slots:
      src: {pool: log_sources}
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:12:05", level: warning, source: "{src.proc}", message: "{src.warn}", log: system}}
      - {op: state, path: system_logs.view.source_filter, value: ""}
      - {op: state, path: system_logs.view.search, value: ""}
      - {op: state, path: system_logs.view.log, value: {macos: all, windows: application, linux: all}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system_logs.view.source_filter, value: "{src.proc}"}
        - {kind: state, path: system_logs.view.log, value: {macos: all, windows: system, linux: all}}

  - id: search_messages
    revision: 2
    text:
      - macos: 'Search the Console messages for "{word}".'
        windows: 'In Event Viewer, open Windows Logs > System and use Find to look for "{word}".'
        linux: 'In Logs, search all messages for "{word}".'
      - 'Look through the logs for anything mentioning "{word}" using the search in {app}.'
      - 'Can you search {app} for "{word}"?'
    slots:
      word: {pool: search_words}
    setup:
      - {op: state, path: system_logs.view.search, value: ""}
      - {op: state, path: system_logs.view.log, value: {macos: all, windows: application, linux: all}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system_logs.view.search, value: "{word}"}
        - {kind: state, path: system_logs.view.log, value: {macos: all, windows: system, linux: all}}

  - id: errors_only
    revision: 2
    text:
      - macos: '{reason} In Console, switch the list to Errors and Faults only.'
        windows: '{reason} In Event Viewer, filter the System log to show only Critical and Error events.'
        linux: '{reason} In Logs, open the Important category so only errors and worse are listed.'
      - '{reason} Make {app} show only errors and critical problems, hiding warnings and informational messages.'
    slots:
      reason: {values: ["My computer keeps freezing.", "An app crashed twice today.", "IT asked me to check for problems.", "Something went wrong during the last restart."]}
    setup:
      - {op: state, path: system_logs.view.levels, value: []}
      - {op: state, path: system_logs.view.log, value: {macos: all, windows: application, linux: all}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system_logs.view.log, value: {macos: all, windows: system, linux: all}}
        - {kind: state, path: system_logs.view.levels, op: contains, value: error}
        - {kind: state, path: system_logs.view.levels, op: contains, value: critical}
        - {kind: state, path: system_logs.view.levels, op: not_contains, value: warning}
        - {kind: state, path: system_logs.view.levels, op: not_contains, value: info}

  - id: errors_from_source
    revision: 2
    text:
      - macos: 'In Console, show only the errors and faults logged by {src.proc}: filter by that process and turn on Errors and Faults.'
        windows: 'In Event Viewer, filter the System log to the source {src.proc} and to the Critical and Error levels.'
        linux: 'In Logs, open Important and filter by the Process Name {src.proc}, so only its serious messages are shown.'
      - 'I think {src.label} is misbehaving. Make {app} list only the errors (and worse) from {src.proc}.'
    slots:
      src: {pool: log_sources}
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 10:02:44", level: error, source: "{src.proc}", message: "{src.error}", log: system}}
      - {op: state, path: system_logs.view.source_filter, value: ""}
      - {op: state, path: system_logs.view.levels, value: []}
      - {op: state, path: system_logs.view.log, value: {macos: all, windows: application, linux: all}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system_logs.view.source_filter, value: "{src.proc}"}
        - {kind: state, path: system_logs.view.log, value: {macos: all, windows: system, linux: all}}
        - {kind: state, path: system_logs.view.levels, op: contains, value: error}
        - {kind: state, path: system_logs.view.levels, op: contains, value: critical}
        - {kind: state, path: system_logs.view.levels, op: not_contains, value: warning}
        - {kind: state, path: system_logs.view.levels, op: not_contains, value: info}

  - id: export_source_messages
    text:
      - macos: 'In Console, filter to the process {src.proc}, select all its messages, copy them, and save them in a new TextEdit file ~/Documents/{file}.'
        windows: 'In Event Viewer, filter the System log to the source {src.proc}, then use Save Filtered Log File As to save it as text to Documents\{file}.'
        linux: 'In Logs, filter by the Process Name {src.proc} and use Export to save those messages as {file} in Documents.'
      - 'Support wants the {src.label} log messages ({src.proc}) and nothing else. Put them in a text file called {file} in Documents.'
    slots:
      src: {pool: log_sources}
      file: {pool: export_files}
      other: {pool: log_sources, hidden: true}
    distinct: [[src, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:15:10", level: info, source: "{src.proc}", message: "{src.info}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:40:31", level: error, source: "{other.proc}", message: "{other.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:05:52", level: warning, source: "{src.proc}", message: "{src.warn}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:30:17", level: info, source: "{other.proc}", message: "{other.info}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 10:11:03", level: error, source: "{src.proc}", message: "{src.error}", log: system}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", contains: ["{src.info}", "{src.warn}", "{src.error}"]}
        - {kind: file_content, path: "~/Documents/{file}", not_contains: ["{other.error}", "{other.info}"]}

  - id: write_latest_error
    text:
      - 'Find the most recent error logged by {src.proc} in {app} and copy its message into Documents/{file}.'
      - '{src.label} failed again this morning. Look up the latest {src.proc} error in {app} and save just that message in a text file {file} in Documents.'
    slots:
      src: {pool: log_sources}
      file: {pool: answer_files}
      other: {pool: log_sources, hidden: true}
    distinct: [[src, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:10:44", level: error, source: "{src.proc}", message: "{src.error2}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 11:40:09", level: error, source: "{src.proc}", message: "{src.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 11:52:30", level: warning, source: "{src.proc}", message: "{src.warn}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 12:05:16", level: error, source: "{other.proc}", message: "{other.error}", log: system}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", contains: "{src.error}"}
        - {kind: file_content, path: "~/Documents/{file}", not_contains: ["{src.error2}", "{src.warn}", "{other.error}"]}

  - id: count_source_errors
    text:
      - 'How many errors (not warnings) has {src.proc} logged today? Count them in {app} and write just the number into Documents/{file}.'
      - 'Use {app} to count the error entries from {src.proc} ({src.label}) for today, and save the count in {file} in Documents.'
    slots:
      src: {pool: log_sources}
      file: {values: [error-count.txt, count.txt, how-many.txt]}
      other: {pool: log_sources, hidden: true}
      l1: {pool: levels2, hidden: true}
      l2: {pool: levels2, hidden: true}
      l3: {pool: levels2, hidden: true}
      l4: {pool: levels2, hidden: true}
      m1: {derive: "src.error if l1 == 'error' else src.warn"}
      m2: {derive: "src.error2 if l2 == 'error' else src.warn"}
      m3: {derive: "src.error if l3 == 'error' else src.warn"}
      m4: {derive: "src.error2 if l4 == 'error' else src.warn"}
      count: {derive: "(l1 == 'error') + (l2 == 'error') + (l3 == 'error') + (l4 == 'error')"}
    distinct: [[src, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 07:58:12", level: "{l1}", source: "{src.proc}", message: "{m1}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:21:40", level: "{l2}", source: "{src.proc}", message: "{m2}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 10:03:05", level: error, source: "{other.proc}", message: "{other.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 11:47:29", level: "{l3}", source: "{src.proc}", message: "{m3}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 13:15:51", level: "{l4}", source: "{src.proc}", message: "{m4}", log: system}}
    checker: {kind: file_content, path: "~/Documents/{file}", equals: "{count}"}

  - id: crash_time
    text:
      - 'When did {crashed.label} crash today? Find the crash in {app} and write the time (24-hour HH:MM) into Documents/crash-time.txt.'
      - macos: 'In Console, open Crash Reports, find today''s {crashed.label} crash and write its time as HH:MM (24-hour) into ~/Documents/crash-time.txt.'
        windows: 'In Event Viewer''s Application log, find today''s Application Error event for {crashed.proc} and write its time as HH:MM (24-hour) into Documents\crash-time.txt.'
        linux: 'In Logs, find the message saying {crashed.proc} dumped core today and write its time as HH:MM (24-hour) into Documents/crash-time.txt.'
    slots:
      crashed: {pool: crash_apps}
      other: {pool: crash_apps, hidden: true}
      at: {pool: times, hidden: true}
      other_at: {pool: times, hidden: true}
      fmt: {pool: crash_formats, hidden: true}
    distinct: [[crashed, other], [at, other_at]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 {other_at.h24}:08", level: error, source: "{fmt.src}", message: "{fmt.pre}{other.proc}{fmt.post}", log: "{fmt.log}"}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 {at.h24}:37", level: error, source: "{fmt.src}", message: "{fmt.pre}{crashed.proc}{fmt.post}", log: "{fmt.log}"}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/crash-time.txt", contains: "{at.h24}"}
        - {kind: file_content, path: "~/Documents/crash-time.txt", not_contains: "{other_at.h24}"}

  - id: which_app_crashed
    text:
      - 'One app crashed this morning. Find out in {app} which one, and write its name into {file} on the Desktop.'
      - 'Check the crash entries in {app}: which application crashed today? Put its name in Desktop/{file}.'
    slots:
      file: {values: [crashed-app.txt, crash.txt, what-crashed.txt, answer.txt]}
      crashed: {pool: crash_apps, hidden: true}
      bystander: {pool: crash_apps, hidden: true}
      fmt: {pool: crash_formats, hidden: true}
    distinct: [[crashed, bystander]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:55:02", level: info, source: "{bystander.proc}", message: "Started, version 4.41.105", log: application}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:48:19", level: error, source: "{fmt.src}", message: "{fmt.pre}{crashed.proc}{fmt.post}", log: "{fmt.log}"}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Desktop/{file}", contains: "{crashed.key}"}
        - {kind: file_content, path: "~/Desktop/{file}", not_contains: "{bystander.key}"}

  - id: count_app_crashes
    text:
      - 'How many times did {crashed.label} crash today? Count its crash entries in {app} and write the number into Documents/crash-count.txt.'
      - '{crashed.label} keeps crashing. Use {app} to count today''s {crashed.label} crashes and save only the number in crash-count.txt in Documents.'
    slots:
      crashed: {pool: crash_apps}
      other: {pool: crash_apps, hidden: true}
      fmt: {pool: crash_formats, hidden: true}
      n: {values: [1, 2, 3, 4], hidden: true}
      a2: {derive: "crashed.proc if n >= 2 else other.proc"}
      a3: {derive: "crashed.proc if n >= 3 else other.proc"}
      a4: {derive: "crashed.proc if n >= 4 else other.proc"}
    distinct: [[crashed, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:20:11", level: error, source: "{fmt.src}", message: "{fmt.pre}{crashed.proc}{fmt.post}", log: "{fmt.log}"}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:52:40", level: error, source: "{fmt.src}", message: "{fmt.pre}{other.proc}{fmt.post}", log: "{fmt.log}"}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:44:36", level: error, source: "{fmt.src}", message: "{fmt.pre}{a2}{fmt.post}", log: "{fmt.log}"}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 11:02:58", level: error, source: "{fmt.src}", message: "{fmt.pre}{a3}{fmt.post}", log: "{fmt.log}"}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 14:31:07", level: error, source: "{fmt.src}", message: "{fmt.pre}{a4}{fmt.post}", log: "{fmt.log}"}}
    checker: {kind: file_content, path: "~/Documents/crash-count.txt", equals: "{n}"}
    # The other app's crashes fill the remaining entries, so counting every crash fails.

  - id: source_of_message
    text:
      - 'Which process logged the message "{src.error}"? Find it in {app} and write the process (or source) name into Documents/{file}.'
      - 'I saw "{src.error}" somewhere in the logs. Use {app} to find which source logged it, and note that name in {file} in Documents.'
    slots:
      src: {pool: log_sources}
      file: {pool: answer_files}
      other: {pool: log_sources, hidden: true}
    distinct: [[src, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:14:22", level: warning, source: "{other.proc}", message: "{other.warn}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:15:03", level: error, source: "{src.proc}", message: "{src.error}", log: system}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", contains: "{src.proc}"}
        - {kind: file_content, path: "~/Documents/{file}", not_contains: "{other.proc}"}

  - id: clear_filters
    text:
      - 'The message list in {app} is still filtered to {src.proc} with a search for "{word}". Clear both so every message shows again.'
      - macos: 'In Console, remove the {src.proc} process filter and the "{word}" search text so the full message list comes back.'
        windows: 'In Event Viewer, use Clear Filter on the System log (it is filtered to {src.proc}) and forget the last Find for "{word}".'
        linux: 'In Logs, clear the Process Name filter for {src.proc} and the search "{word}" so all messages are listed again.'
    slots:
      src: {pool: log_sources}
      word: {pool: search_words}
    setup:
      - {op: state, path: system_logs.view.source_filter, value: "{src.proc}"}
      - {op: state, path: system_logs.view.search, value: "{word}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: system_logs.view.source_filter, value: ""}
        - {kind: state, path: system_logs.view.search, value: ""}

  - id: export_errors
    text:
      - macos: 'In Console, show only Errors and Faults, select all the messages, copy them, and save them in a TextEdit file ~/Documents/{file}.'
        windows: 'In Event Viewer, filter the System log to Critical and Error events and save the filtered log as text to Documents\{file}.'
        linux: 'In Logs, open the Important category and use Export to save it as {file} in Documents.'
      - 'Collect today''s errors, and only the errors, into a text file {file} in Documents using {app}. Leave warnings and informational messages out.'
    slots:
      file: {values: [errors.txt, error-report.txt, problems.txt, for-support.txt]}
      a: {pool: log_sources, hidden: true}
      b: {pool: log_sources, hidden: true}
    distinct: [[a, b]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:01:33", level: info, source: "{a.proc}", message: "{a.info}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:47:12", level: error, source: "{a.proc}", message: "{a.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:33:50", level: warning, source: "{b.proc}", message: "{b.warn}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 10:26:04", level: error, source: "{b.proc}", message: "{b.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 11:12:45", level: warning, source: "{a.proc}", message: "{a.warn}", log: system}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", contains: ["{a.error}", "{b.error}"]}
        - {kind: file_content, path: "~/Documents/{file}", not_contains: ["{a.info}", "{b.warn}", "{a.warn}"]}

  - id: count_failed_logins
    text:
      - 'How many failed sign-in attempts were there today for the account {user}? Check {app} and write the number into Documents/failed-logins.txt.'
      - macos: 'Search Console for failed logins of the user {user}, count them, and write the number into ~/Documents/failed-logins.txt.'
        windows: 'In Event Viewer''s Security log, count today''s "An account failed to log on" events for {user} and write the number into Documents\failed-logins.txt.'
        linux: 'In Logs, open the Security category, count the authentication failures for {user}, and write the number into Documents/failed-logins.txt.'
    slots:
      user: {pool: login_users}
      other: {pool: login_users, hidden: true}
      fmt: {pool: login_formats, hidden: true}
      n: {values: [0, 1, 2, 3, 4], hidden: true}
      e1: {derive: "fmt.fail if n >= 1 else fmt.ok"}
      e2: {derive: "fmt.fail if n >= 2 else fmt.ok"}
      e3: {derive: "fmt.fail if n >= 3 else fmt.ok"}
      e4: {derive: "fmt.fail if n >= 4 else fmt.ok"}
    distinct: [[user, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 07:45:10", level: info, source: "{fmt.src}", message: "{e1}{user}", log: security}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:02:55", level: info, source: "{fmt.src}", message: "{fmt.fail}{other}", log: security}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:17:31", level: info, source: "{fmt.src}", message: "{e2}{user}", log: security}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 12:40:08", level: info, source: "{fmt.src}", message: "{e3}{user}", log: security}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 16:05:49", level: info, source: "{fmt.src}", message: "{e4}{user}", log: security}}
    checker: {kind: file_content, path: "~/Documents/failed-logins.txt", equals: "{n}"}
    # A failed attempt for another account is in the log too; it must not be counted.

  - id: search_and_export
    text:
      - 'Search {app} for "{src.word}" and save the matching messages in a text file {file} in Documents.'
      - macos: 'In Console, search for "{src.word}", copy the matching messages, and save them in a TextEdit file ~/Documents/{file}.'
        windows: 'In Event Viewer, find the System log events mentioning "{src.word}" and save them (Save Selected Events, as text) to Documents\{file}.'
        linux: 'In Logs, search for "{src.word}" and use Export to save the results as {file} in Documents.'
    slots:
      src: {pool: log_sources}
      file: {pool: export_files}
      other: {pool: log_sources, hidden: true}
    distinct: [[src, other]]
    setup:
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 08:33:27", level: error, source: "{other.proc}", message: "{other.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 09:51:14", level: error, source: "{src.proc}", message: "{src.error}", log: system}}
      - {op: item, collection: system.logs.entries, value: {time: "2027-01-04 10:20:40", level: info, source: "{src.proc}", message: "{src.info}", log: system}}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/Documents/{file}", contains: "{src.error}"}
        - {kind: file_content, path: "~/Documents/{file}", not_contains: ["{other.error}", "{src.info}"]}
