# Row 17: System Settings / Settings / GNOME Settings.
#
# Pane names follow each OS: macOS System Settings (Appearance, Wallpaper, Displays >
# Night Shift, Wi-Fi, Bluetooth, Sound, Focus, Notifications, Lock Screen, Keyboard,
# Trackpad, General > Date & Time, General > Language & Region, Users & Groups, Privacy
# & Security); Windows 11 Settings (Personalization > Colors / Background, System >
# Display / Sound / Notifications / Power & battery, Network & internet > Wi-Fi,
# Bluetooth & devices, Time & language, Accounts > Other users, Privacy & security >
# Location); GNOME Settings 46 (Appearance, Displays > Night Light, Wi-Fi, Bluetooth,
# Sound, Notifications, Power, Keyboard, Mouse & Touchpad, System > Date & Time /
# Region & Language / Users, Privacy & Security > Location).
#
# State the checkers and setups use (the simulated desktop implements it). Every
# checker reads the one path its setting is stored at, so the right value set in
# another place (the mouse instead of the touchpad, the output volume instead of the
# alert volume, the display language instead of the formats) fails.
#   system.appearance.theme            str: light | dark | auto (macOS Appearance; Windows
#                                      "Choose your mode"; GNOME Style: Default = light)
#   system.appearance.accent_color     str: blue | purple | pink | red | orange | yellow |
#                                      green | gray (the colour's plain name; macOS's
#                                      Graphite and GNOME's Slate are gray; macOS also
#                                      has multicolor, its default)
#   system.display.night_light         bool: Night Shift / Night light / Night Light is on
#   system.display.night_light_schedule  str: off | sunset_to_sunrise | custom
#   system.display.night_light_from    str: 'HH:MM' (24 h) start of the custom schedule
#   system.display.night_light_to      str: 'HH:MM' (24 h) end of the custom schedule
#   system.desktop.wallpaper           str: path of the desktop picture ('~/Pictures/a.jpg')
#                                      or 'default' for the OS's own wallpaper
#   system.wifi.enabled                bool: the Wi-Fi radio is on
#   system.wifi.network                str | null: name (SSID) of the joined network
#   system.wifi.available_networks     list of {name, security, password}: networks in
#                                      range; joining succeeds only with the right password.
#                                      The password is the network's (a setup writes it;
#                                      a real environment sets it on its test access
#                                      point), never read back: system.wifi.network naming
#                                      a secured network proves its password was given
#   system.bluetooth.enabled           bool: the Bluetooth radio is on
#   system.bluetooth.devices           list of {name, paired: bool, connected: bool}
#   system.sound.output_volume         int 0-100: volume of the current output device
#                                      (the same value audio_settings shows for it)
#   system.sound.output_muted          bool
#   system.sound.alert_volume          int 0-100: macOS Sound Effects > Alert volume;
#                                      Windows Volume mixer > System sounds; GNOME Volume
#                                      Levels > System Sounds
#   system.notifications.do_not_disturb  bool: macOS Do Not Disturb Focus; Windows and
#                                      GNOME Do Not Disturb
#   system.notifications.apps          list of {app, allowed: bool}: per-app notifications
#   system.power.screen_off_minutes    int: turn the display off after this many idle
#                                      minutes on power (macOS Lock Screen; Windows Screen
#                                      and sleep; GNOME Power > Screen Blank)
#   system.keyboard.input_sources      list of str: keyboard layouts ('U.S.', 'German')
#   system.touchpad.natural_scrolling  bool: content follows the fingers on the touchpad
#                                      (Windows: "Down motion scrolls up")
#   system.mouse.natural_scrolling     bool: the same for a mouse (distinct from the above)
#   system.datetime.auto_timezone      bool: the time zone is set from the location
#   system.datetime.timezone           str: IANA zone ('Asia/Tokyo')
#   system.datetime.format_24h         bool: clock shows 24-hour time
#   system.language.region             str: formats region, by country ('Germany');
#                                      Windows "Regional format", GNOME "Formats"
#   system.language.preferred          str: display language ('English'); not the region
#   system.users                       list of {full_name, username, account_type:
#                                      standard | administrator, password}. No OS shows
#                                      a password: password is one the account accepts.
#                                      The simulated desktop keeps what was typed when the
#                                      account was made; a real environment tests the
#                                      password a checker names (macOS `dscl . -authonly`,
#                                      Windows LogonUser, Linux PAM) and reports it when it
#                                      signs the user in, null otherwise
#   system.privacy.location_services   bool
app: system_settings

pools:
  accent_choices: [purple, pink, red, orange, yellow, green]
  night_starts:
    - {text: "8:00 PM", h24: "20:00"}
    - {text: "8:30 PM", h24: "20:30"}
    - {text: "9:00 PM", h24: "21:00"}
    - {text: "9:30 PM", h24: "21:30"}
    - {text: "10:00 PM", h24: "22:00"}
  night_ends:
    - {text: "6:00 AM", h24: "06:00"}
    - {text: "6:30 AM", h24: "06:30"}
    - {text: "7:00 AM", h24: "07:00"}
    - {text: "7:30 AM", h24: "07:30"}
  wallpaper_pictures: [beach-sunset.jpg, mountain-trail.jpg, family-dinner.jpg, cat-sleeping.jpg, IMG_2041.jpg, IMG_3187.jpg]
  wifi_passwords: [sunflower-2027, BlueHarbor88, coffee4everyone, maple-street-12, quiet-reading-room, Lantern7Bridge]
  notifying_apps: [Slack, Microsoft Teams, Spotify, Zoom, Discord, WhatsApp]
  keyboard_layouts: [German, French, Spanish, Italian, Swedish, Greek]
  format_regions:
    - {name: United Kingdom, the: the United Kingdom, win: English (United Kingdom)}
    - {name: Germany, the: Germany, win: German (Germany)}
    - {name: Canada, the: Canada, win: English (Canada)}
    - {name: Australia, the: Australia, win: English (Australia)}
    - {name: France, the: France, win: French (France)}
    - {name: Japan, the: Japan, win: Japanese (Japan)}
  new_user_passwords: [Welcome-2027, Garden!Path42, blue-kettle-19, Orchard#Lane7]

templates:
  - id: appearance_mode
    text:
      - macos: 'Switch the Mac to {mode.word} mode: in System Settings > Appearance, choose {mode.mac}.'
        windows: 'Switch Windows to {mode.word} mode: in Settings > Personalization > Colors, set "Choose your mode" to {mode.win}.'
        linux: 'Switch the desktop to {mode.word} mode by picking the {mode.gnome} style in GNOME Settings > Appearance.'
      - 'The screen feels {mode.why}. Can you put the whole system in {mode.word} mode from {app}?'
    slots:
      mode:
        values:
          - {word: dark, value: dark, start: light, mac: Dark, win: Dark, gnome: Dark, why: far too bright at night}
          - {word: light, value: light, start: dark, mac: Light, win: Light, gnome: Default, why: hard to read in this sunny room}
    setup:
      - {op: state, path: system.appearance.theme, value: "{mode.start}"}
    checker: {kind: state, path: system.appearance.theme, value: "{mode.value}"}

  - id: accent_color
    text:
      - macos: 'In System Settings > Appearance, set the accent color to {color}.'
        windows: 'Go to Settings > Personalization > Colors, set Accent color to Manual and pick a {color} swatch.'
        linux: 'Open GNOME Settings > Appearance and choose the {color} accent color.'
      - 'I''d like {color} highlights on buttons and selected items. Change the system accent color in {app}.'
      - 'Can you make {color} the accent color of the desktop?'
    slots:
      color: {pool: accent_choices}
    setup:
      - {op: state, path: system.appearance.accent_color, value: blue}
    checker: {kind: state, path: system.appearance.accent_color, value: "{color}"}

  - id: night_light_schedule
    text:
      - macos: 'Open System Settings > Displays > {feature}…, set the schedule to Custom, and have it run from {start.text} to {end.text}.'
        windows: 'In Settings > System > Display > {feature}, turn on "Schedule night light", choose Set hours, and set it to turn on at {start.text} and off at {end.text}.'
        linux: 'In GNOME Settings > Displays > {feature}, turn it on with a Manual Schedule from {start.text} to {end.text}.'
      - 'I want warmer screen colors every evening. Schedule {feature} to run from {start.text} until {end.text}.'
      - 'Set up a custom {feature} schedule in {app}: on at {start.text}, off at {end.text}.'
    slots:
      feature: {values: [{macos: Night Shift, windows: Night light, linux: Night Light}]}
      start: {pool: night_starts}
      end: {pool: night_ends}
    setup:
      - {op: state, path: system.display.night_light, value: false}
      - {op: state, path: system.display.night_light_schedule, value: "off"}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.display.night_light_schedule, value: custom}
        - {kind: state, path: system.display.night_light_from, value: "{start.h24}"}
        - {kind: state, path: system.display.night_light_to, value: "{end.h24}"}

  - id: wallpaper_from_pictures
    text:
      - macos: 'Use {img} from my Pictures folder as the desktop wallpaper (System Settings > Wallpaper > Add Photo).'
        windows: 'Set {img} from the Pictures folder as my desktop background (Settings > Personalization > Background, Picture, Browse photos).'
        linux: 'Make {img} from the Pictures folder the desktop background (GNOME Settings > Appearance > Add Picture).'
      - 'I want to see {img} every time I look at my desktop. It is in Pictures; set it as the wallpaper in {app}.'
      - 'Change the desktop picture to Pictures/{img}.'
    slots:
      img: {pool: wallpaper_pictures}
    setup:
      - {op: file, path: "~/Pictures/{img}", content: "(JPEG image data)"}
      - {op: state, path: system.desktop.wallpaper, value: default}
    checker: {kind: state, path: system.desktop.wallpaper, value: "~/Pictures/{img}"}

  - id: wifi_join_network
    text:
      - 'Connect this computer to the "{net}" Wi-Fi network. The password is {pw}.'
      - macos: 'Open System Settings > Wi-Fi, join "{net}" and enter the password {pw}.'
        windows: 'In Settings > Network & internet > Wi-Fi, show the available networks, connect to "{net}" and type the password {pw}.'
        linux: 'In GNOME Settings > Wi-Fi, pick "{net}" from the visible networks and connect with the password {pw}.'
      - 'I need to get online through "{net}" (password: {pw}). Can you join it for me?'
    slots:
      net: {pool: wifi_networks}
      pw: {pool: wifi_passwords}
      other: {pool: wifi_networks, hidden: true}
      wifi_on: {values: [true, false], hidden: true}
      current: {derive: "other if wifi_on else None"}
    distinct: [[net, other]]
    setup:
      - {op: state, path: system.wifi.enabled, value: "{wifi_on}"}
      - {op: state, path: system.wifi.network, value: "{current}"}
      - {op: item, collection: system.wifi.available_networks, value: {name: "{net}", security: WPA2 Personal, password: "{pw}"}}
      - {op: item, collection: system.wifi.available_networks, value: {name: "{other}", security: WPA2 Personal, password: other-password-1}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.wifi.enabled, value: true}
        - {kind: state, path: system.wifi.network, value: "{net}", match: exact}

  - id: bluetooth_connect_device
    text:
      - 'Connect my {dev} over Bluetooth; it is already paired with this computer.'
      - macos: 'In System Settings > Bluetooth, connect the paired {dev} (turn Bluetooth on first if it is off).'
        windows: 'Go to Settings > Bluetooth & devices and connect the {dev}, which is already paired. Turn Bluetooth on if needed.'
        linux: 'Open GNOME Settings > Bluetooth and switch on the connection to the paired {dev}, turning Bluetooth on if it is off.'
      - 'My {dev} is not connected. Can you connect it from the Bluetooth page of {app}?'
    slots:
      dev: {pool: bluetooth_devices}
      bt_on: {values: [true, false], hidden: true}
    setup:
      - {op: state, path: system.bluetooth.enabled, value: "{bt_on}"}
      - {op: item, collection: system.bluetooth.devices, value: {name: "{dev}", paired: true, connected: false}}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.bluetooth.enabled, value: true}
        - {kind: item, collection: system.bluetooth.devices, where: {name: "{dev}", connected: true}}

  - id: output_volume
    text:
      - 'Set the sound output volume to {level}% in {app}.'
      - macos: 'In System Settings > Sound, drag the Output volume slider to {level}%.'
        windows: 'Go to Settings > System > Sound and set the output Volume slider to {level}.'
        linux: 'In GNOME Settings > Sound, set the Output Volume slider to {level}%.'
      - 'The speakers are at half volume. I want them at {level}% instead.'
    slots:
      level: {values: [20, 30, 40, 60, 70, 80]}
    setup:
      - {op: state, path: system.sound.output_volume, value: 50}
      - {op: state, path: system.sound.output_muted, value: false}
    checker: {kind: state, path: system.sound.output_volume, op: approx, value: "{level}", tolerance: 4}
    # The macOS and GNOME sliders show no number, so the checker allows +/-4; the
    # sampled levels are at least 10 away from the starting 50.

  - id: alert_volume
    text:
      - macos: 'Lower the Alert volume in System Settings > Sound > Sound Effects to {level}%, without touching the output volume.'
        windows: 'In Settings > System > Sound > Volume mixer, set System sounds to {level} and leave the main volume alone.'
        linux: 'In GNOME Settings > Sound > Volume Levels, set System Sounds to {level}% and leave the output volume as it is.'
      - 'Alert beeps are too loud, but my music volume is fine. Turn just the system alert sounds down to {level}%.'
    slots:
      level: {values: [10, 20, 25, 30, 40, 50]}
    setup:
      - {op: state, path: system.sound.alert_volume, value: 75}
      - {op: state, path: system.sound.output_volume, value: 60}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.sound.alert_volume, op: approx, value: "{level}", tolerance: 4}
        - {kind: state, path: system.sound.output_volume, op: approx, value: 60, tolerance: 1}

  - id: do_not_disturb
    text:
      - macos: 'Turn {want.word} the Do Not Disturb Focus on this Mac.'
        windows: 'Turn {want.word} Do not disturb in Settings > System > Notifications.'
        linux: 'Switch Do Not Disturb {want.word} in GNOME Settings > Notifications.'
      - '{want.reason} Please turn Do Not Disturb {want.word}.'
    slots:
      want:
        values:
          - {word: "on", value: true, start: false, reason: "I'm about to present my screen and don't want any pop-ups."}
          - {word: "off", value: false, start: true, reason: "I keep missing messages because notifications are silenced."}
    setup:
      - {op: state, path: system.notifications.do_not_disturb, value: "{want.start}"}
    checker: {kind: state, path: system.notifications.do_not_disturb, value: "{want.value}"}

  - id: app_notifications_off
    text:
      - macos: 'In System Settings > Notifications, open {napp} under Application Notifications and turn off Allow notifications.'
        windows: 'Go to Settings > System > Notifications and switch off notifications for {napp}.'
        linux: 'In GNOME Settings > Notifications, open {napp} in the app list and turn its notifications off.'
      - '{napp} keeps interrupting me. Turn off its notifications, but leave everything else as it is.'
      - 'Can you stop {napp} from showing notifications? Do it in {app}, not with Do Not Disturb.'
    slots:
      napp: {pool: notifying_apps}
    setup:
      - {op: item, collection: system.notifications.apps, value: {app: "{napp}", allowed: true}}
      - {op: state, path: system.notifications.do_not_disturb, value: false}
    checker:
      kind: all
      checks:
        - {kind: item, collection: system.notifications.apps, where: {app: "{napp}", allowed: false}}
        - {kind: state, path: system.notifications.do_not_disturb, value: false}

  - id: screen_off_after
    text:
      - macos: 'In System Settings > Lock Screen, set "Turn display off on power adapter when inactive" to {minutes.text}.'
        windows: 'In Settings > System > Power & battery > Screen and sleep, set "When plugged in, turn off my screen after" to {minutes.text}.'
        linux: 'In GNOME Settings > Power, set Screen Blank to {minutes.text}.'
      - 'To save power, have the display switch off after {minutes.text} of inactivity.'
    slots:
      minutes:
        values:
          - {n: 1, text: 1 minute}
          - {n: 2, text: 2 minutes}
          - {n: 3, text: 3 minutes}
          - {n: 5, text: 5 minutes}
    setup:
      - {op: state, path: system.power.screen_off_minutes, value: 10}
    checker: {kind: state, path: system.power.screen_off_minutes, value: "{minutes.n}"}

  - id: add_input_source
    text:
      - macos: 'Add the {layout} keyboard layout in System Settings > Keyboard > Text Input (Input Sources > Edit > +), keeping the current one.'
        windows: 'Add a {layout} keyboard in Settings > Time & language > Language & region, keeping the keyboard I have now.'
        linux: 'In GNOME Settings > Keyboard, use Add Input Source to add {layout}, keeping the existing layout.'
      - 'I also type in {layout}. Add that keyboard layout next to the one I already use.'
      - 'Can you set things up so I can switch between my current keyboard and a {layout} one?'
    slots:
      layout: {pool: keyboard_layouts}
      base: {values: [{macos: U.S., windows: US, linux: English (US)}], hidden: true}
    setup:
      - {op: state, path: system.keyboard.input_sources, value: ["{base}"]}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.keyboard.input_sources, op: contains, value: "{layout}"}
        - {kind: state, path: system.keyboard.input_sources, op: contains, value: "{base}"}

  - id: touchpad_natural_scrolling
    text:
      - macos: 'Turn {want.word} Natural scrolling for the trackpad in System Settings > Trackpad > Scroll & Zoom.'
        windows: 'In Settings > Bluetooth & devices > Touchpad > Scroll & zoom, set Scrolling direction to "{want.win}".'
        linux: 'Turn {want.word} Natural Scrolling for the touchpad in GNOME Settings > Mouse & Touchpad.'
      - 'Scrolling on the touchpad feels backwards to me. {want.goal}'
    slots:
      want:
        values:
          - {word: "on", value: true, start: false, win: Down motion scrolls up, goal: "Make the content move with my fingers, like on a phone (natural scrolling on)."}
          - {word: "off", value: false, start: true, win: Down motion scrolls down, goal: "Make swiping down scroll the page down (natural scrolling off)."}
    setup:
      - {op: state, path: system.touchpad.natural_scrolling, value: "{want.start}"}
      - {op: state, path: system.mouse.natural_scrolling, value: false}
    checker: {kind: state, path: system.touchpad.natural_scrolling, value: "{want.value}"}

  - id: timezone_manual
    text:
      - macos: 'In System Settings > General > Date & Time, turn off "Set time zone automatically using your current location" and set the time zone to {tz.name}.'
        windows: 'In Settings > Time & language > Date & time, turn off "Set time zone automatically" and choose the time zone for {tz.name}.'
        linux: 'In GNOME Settings > System > Date & Time, turn off Automatic Time Zone and pick {tz.name} as the time zone.'
      - 'I''m working on {tz.name} time for the next few weeks. Stop the computer from choosing the time zone by itself and set it to {tz.name}.'
      - 'Set the clock to the {tz.name} time zone by hand (not automatically) in {app}.'
    slots:
      tz: {pool: timezones}
    setup:
      - {op: state, path: system.datetime.auto_timezone, value: true}
      - {op: state, path: system.datetime.timezone, value: America/Chicago}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.datetime.auto_timezone, value: false}
        - {kind: state, path: system.datetime.timezone, value: "{tz.zone}"}

  - id: clock_format
    text:
      - macos: 'In System Settings > General > Date & Time, set the clock to {want.word} time with the "24-hour time" switch.'
        windows: 'In Settings > Time & language > Language & region > Regional format, use Change formats to pick a {want.word} short time format.'
        linux: 'In GNOME Settings > System > Date & Time, set Time Format to {want.gnome}.'
      - 'I prefer reading the time in {want.word} format. Change the clock setting in {app}.'
    slots:
      want:
        values:
          - {word: 24-hour, gnome: 24-hour, value: true, start: false}
          - {word: 12-hour, gnome: AM/PM, value: false, start: true}
    setup:
      - {op: state, path: system.datetime.format_24h, value: "{want.start}"}
    checker: {kind: state, path: system.datetime.format_24h, value: "{want.value}"}

  - id: region_formats
    text:
      - macos: 'In System Settings > General > Language & Region, change the Region to {region.name}. Keep the language as it is.'
        windows: 'In Settings > Time & language > Language & region, set Regional format to {region.win}, without changing the Windows display language.'
        linux: 'In GNOME Settings > System > Region & Language, set Formats to {region.name}; do not change the Language.'
      - 'Dates, numbers and currency should look the way they do in {region.the}, but the menus should stay in English. Set that up.'
      - 'Change the region used for formats to {region.the} in {app}.'
    slots:
      region: {pool: format_regions}
    setup:
      - {op: state, path: system.language.region, value: United States}
      - {op: state, path: system.language.preferred, value: English}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.language.region, value: "{region.name}"}
        - {kind: state, path: system.language.preferred, value: English}

  - id: add_user
    revision: 2
    text:
      - macos: 'In System Settings > Users & Groups, add {acct.a} user for {person.name} with the account name {username} and the password {pw}.'
        windows: 'In Settings > Accounts > Other users, add a local account (no Microsoft account) named {username} for {person.name} with the password {pw}, and make it {acct.a} account.'
        linux: 'In GNOME Settings > System > Users, add {acct.a} user {person.name} with the username {username} and the password {pw}.'
      - '{person.first} will be sharing this computer. Create {acct.a} account for {person.name}: username {username}, password {pw}.'
    slots:
      person: {pool: people}
      acct:
        values:
          - {word: standard, a: a standard, value: standard}
          - {word: administrator, a: an administrator, value: administrator}
      pw: {pool: new_user_passwords}
      username: {derive: "lower(person.first)"}
    checker:
      kind: item
      collection: system.users
      where: {username: "{username}", account_type: "{acct.value}", password: {value: "{pw}", match: exact}}

  - id: location_services
    text:
      - macos: 'Turn {want.word} Location Services in System Settings > Privacy & Security.'
        windows: 'Turn {want.word} Location services in Settings > Privacy & security > Location.'
        linux: 'Turn {want.word} Automatic Device Location in GNOME Settings > Privacy & Security > Location.'
      - '{want.reason} Switch location services {want.word} for the whole system.'
    slots:
      want:
        values:
          - {word: "off", value: false, start: true, reason: "I don't want any app to know where I am."}
          - {word: "on", value: true, start: false, reason: "The weather and maps apps can't find where I am."}
    setup:
      - {op: state, path: system.privacy.location_services, value: "{want.start}"}
    checker: {kind: state, path: system.privacy.location_services, value: "{want.value}"}
