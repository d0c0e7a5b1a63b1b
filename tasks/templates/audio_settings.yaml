# Row 38: Audio MIDI Setup / Sound settings / Volume Control (pavucontrol).
#
# What the three have in common: a list of output and input devices, the default
# device for each direction (Audio MIDI Setup's "Use This Device for Sound Output",
# Windows "Choose where to play sound", pavucontrol's "Set as fallback"), each
# device's volume, mute and left/right channel levels, and its speaker layout
# (Audio MIDI Setup "Configure Speakers…", Windows "More sound settings" > Configure,
# pavucontrol Configuration tab profile). Volumes are percentages everywhere; Audio
# MIDI Setup shows them as a Value from 0.0 to 1.0, so its phrasings give both.
#
# State the checkers and setups use: the same system.sound.* tree as system_settings.
# An environment keeps system.sound.output_volume / output_muted (what the Sound
# settings pane shows) equal to the `volume` / `muted` of the current output device.
#   system.sound.output_device   str: name of the default output device
#   system.sound.input_device    str: name of the default input device
#   system.sound.devices         list of {name, kind: output | input, volume: int 0-100,
#                                muted: bool, left_volume: int 0-100, right_volume: int
#                                0-100, speakers: stereo | quadraphonic | 5.1 | 7.1}
#                                (left/right only for output devices; `volume` is the
#                                louder of the two channels; `speakers` only where the
#                                device has more than two outputs)
#   files                        answer files the user is asked to write ('~/Desktop/a.txt')
app: audio_settings

pools:
  audio_outputs: [Scarlett 2i2 USB, Jabra Evolve2 65, Logitech H390 Headset, Sony WH-1000XM5, Dell U2723QE Monitor, Bose Companion 2, AirPods Pro, JBL Flip 6]
  audio_inputs: [Blue Yeti, Shure MV7, Rode NT-USB, Jabra Evolve2 65, Logitech C920 Webcam, Scarlett 2i2 USB]
  audio_headsets: [Jabra Evolve2 65, Logitech H390 Headset, Sony WH-1000XM5, AirPods Pro, Poly Voyager Focus 2, Sennheiser SC 160]
  surround_interfaces: [Sound Blaster X4, Focusrite Scarlett 18i8, Behringer UMC404HD, MOTU M4]
  speaker_layouts:
    - {value: quadraphonic, mac: Quadraphonic, win: Quadraphonic, pa: Analog Surround 4.0 Output, word: four-channel quadraphonic}
    - {value: "5.1", mac: 5.1 Surround, win: 5.1 Surround, pa: Analog Surround 5.1 Output, word: 5.1 surround}
    - {value: "7.1", mac: 7.1 Surround, win: 7.1 Surround, pa: Analog Surround 7.1 Output, word: 7.1 surround}
  device_levels: [20, 30, 40, 60, 70, 80, 90]
  mic_levels: [25, 35, 45, 65, 75, 85]
  channel_splits:
    - {left: 100, right: 60, louder: left}
    - {left: 60, right: 100, louder: right}
    - {left: 100, right: 40, louder: left}
    - {left: 40, right: 100, louder: right}
    - {left: 100, right: 75, louder: left}
    - {left: 75, right: 100, louder: right}
  answer_files: [audio-device.txt, current-output.txt, speakers.txt, sound-check.txt]
  answer_folders:
    - {dir: Desktop, where: on the Desktop}
    - {dir: Documents, where: in the Documents folder}

templates:
  - id: default_output_device
    text:
      - macos: 'In Audio MIDI Setup, Control-click {dev} in the device list and choose "Use This Device for Sound Output".'
        windows: 'In Sound settings, under "Choose where to play sound", pick {dev} as the output device.'
        linux: 'In Volume Control, open the Output Devices tab and set {dev} as the fallback (default) output.'
      - 'Send all sound to {dev} from now on: make it the default output device in {app}.'
      - 'I want to hear audio through {dev} instead of {builtin}. Switch the output over.'
    slots:
      dev: {pool: audio_outputs}
      builtin: {values: [{macos: MacBook Pro Speakers, windows: Speakers (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{builtin}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: false}}
      - {op: state, path: system.sound.output_device, value: "{builtin}"}
    checker: {kind: state, path: system.sound.output_device, value: "{dev}", match: exact}

  - id: default_input_device
    text:
      - macos: 'Make {mic} the Mac''s sound input: in Audio MIDI Setup, Control-click it and choose "Use This Device for Sound Input".'
        windows: 'In Sound settings, under Input, choose {mic} as the device for speaking or recording.'
        linux: 'In Volume Control''s Input Devices tab, set {mic} as the fallback input device.'
      - 'Recordings should come from {mic}, not {builtin}. Change the default input in {app}.'
      - 'Can you make {mic} the default microphone?'
    slots:
      mic: {pool: audio_inputs}
      builtin: {values: [{macos: MacBook Pro Microphone, windows: Microphone Array (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{builtin}", kind: input, volume: 60, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: 60, muted: false}}
      - {op: state, path: system.sound.input_device, value: "{builtin}"}
    checker: {kind: state, path: system.sound.input_device, value: "{mic}", match: exact}

  - id: headset_for_calls
    text:
      - 'I''m about to join a video call. Use the {headset} for both sound output and input.'
      - macos: 'In Audio MIDI Setup, set {headset} as the device for sound output and also for sound input.'
        windows: 'In Sound settings, choose {headset} both where to play sound and as the input device.'
        linux: 'In Volume Control, set {headset} as the fallback device on both the Output Devices and the Input Devices tabs.'
      - 'Switch the default speaker and microphone to my {headset} in {app}.'
    slots:
      headset: {pool: audio_headsets}
      out_builtin: {values: [{macos: MacBook Pro Speakers, windows: Speakers (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
      in_builtin: {values: [{macos: MacBook Pro Microphone, windows: Microphone Array (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{out_builtin}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{in_builtin}", kind: input, volume: 60, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{headset}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{headset}", kind: input, volume: 60, muted: false}}
      - {op: state, path: system.sound.output_device, value: "{out_builtin}"}
      - {op: state, path: system.sound.input_device, value: "{in_builtin}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.sound.output_device, value: "{headset}", match: exact}
        - {kind: state, path: system.sound.input_device, value: "{headset}", match: exact}

  - id: back_to_builtin_output
    text:
      - 'Sound is still going to {dev}, which I have put away. Switch the output back to {builtin}.'
      - macos: 'Open Audio MIDI Setup and choose "Use This Device for Sound Output" for {builtin}, so {dev} is no longer used.'
        windows: 'In Sound settings, change the output from {dev} back to {builtin}.'
        linux: 'In Volume Control''s Output Devices tab, make {builtin} the fallback output again instead of {dev}.'
    slots:
      dev: {pool: audio_outputs}
      builtin: {values: [{macos: MacBook Pro Speakers, windows: Speakers (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}]}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{builtin}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: false}}
      - {op: state, path: system.sound.output_device, value: "{dev}"}
    checker: {kind: state, path: system.sound.output_device, value: "{builtin}", match: exact}

  - id: device_output_volume
    revision: 2
    text:
      - macos: 'In Audio MIDI Setup, select {dev} and on its Output tab set the Master volume to {frac:.2f} ({level}%).'
        windows: 'In Sound settings, open the properties of {dev} and set its volume to {level}.'
        linux: 'On the Output Devices tab of Volume Control, set the volume of {dev} to {level}%.'
      - 'Set the output volume of {dev} to {level}% in {app}; leave the other devices as they are.'
      - 'Can you change how loud {dev} plays to {level}%?'
    slots:
      dev: {pool: audio_outputs}
      level: {pool: device_levels}
      frac: {derive: "level / 100"}
      other: {pool: audio_outputs, hidden: true}
    distinct: [[dev, other]]
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: false, left_volume: 50, right_volume: 50}}
      - {op: item, collection: system.sound.devices, value: {name: "{other}", kind: output, volume: 35, muted: false, left_volume: 35, right_volume: 35}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: system.sound.devices, where: {name: "{dev}", kind: output, volume: {op: approx, value: "{level}", tolerance: 3}}}
        - {kind: item, collection: system.sound.devices, where: {name: "{other}", kind: output, volume: 35, muted: false}}

  - id: mic_input_level
    text:
      - macos: 'In Audio MIDI Setup, select {mic} and on its Input tab set the input volume to {frac:.2f} ({level}%).'
        windows: 'In Sound settings, open {mic} under Input and set its Input volume to {level}.'
        linux: 'In Volume Control''s Input Devices tab, set {mic} to {level}%.'
      - 'People say my voice is the wrong level on calls. Set the input level of {mic} to {level}%.'
      - 'Adjust the recording level of {mic} to {level}% using {app}.'
    slots:
      mic: {pool: audio_inputs}
      level: {pool: mic_levels}
      frac: {derive: "level / 100"}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: 55, muted: false}}
    checker:
      kind: item
      collection: system.sound.devices
      where: {name: "{mic}", kind: input, volume: {op: approx, value: "{level}", tolerance: 3}}

  - id: mute_output_device
    revision: 2
    text:
      - macos: 'In Audio MIDI Setup, select {dev}, and on its Output tab tick Mute.'
        windows: 'Mute {dev} from its device page in Sound settings.'
        linux: 'Click the mute button of {dev} on the Output Devices tab of Volume Control.'
      - 'Silence {dev} completely by muting it in {app}. Do not change its volume level.'
    slots:
      dev: {pool: audio_outputs}
      level: {pool: device_levels, hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: "{level}", muted: false}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: system.sound.devices, where: {name: "{dev}", kind: output, muted: true}}
        - {kind: item, collection: system.sound.devices, where: {name: "{dev}", kind: output, volume: "{level}"}}

  - id: mute_microphone
    text:
      - 'Mute {mic} so nothing I say gets picked up.'
      - macos: 'In Audio MIDI Setup, select {mic} and tick Mute on its Input tab.'
        windows: 'In Sound settings, open {mic} under Input and mute it.'
        linux: 'Mute {mic} on the Input Devices tab of Volume Control.'
      - 'Can you mute the {mic} input in {app}? Leave its level where it is.'
    slots:
      mic: {pool: audio_inputs}
      level: {pool: mic_levels, hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: "{level}", muted: false}}
    checker:
      kind: item
      collection: system.sound.devices
      where: {name: "{mic}", kind: input, muted: true, volume: "{level}"}

  - id: unmute_mic_and_set_level
    text:
      - '{mic} is muted and nobody can hear me. Unmute it and set its input level to {level}%.'
      - macos: 'In Audio MIDI Setup, untick Mute for {mic} on its Input tab and set its volume to {frac:.2f} ({level}%).'
        windows: 'In Sound settings, unmute the {mic} input and set its Input volume to {level}.'
        linux: 'On Volume Control''s Input Devices tab, unmute {mic} and set it to {level}%.'
    slots:
      mic: {pool: audio_inputs}
      level: {pool: mic_levels}
      frac: {derive: "level / 100"}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: 10, muted: true}}
    checker:
      kind: item
      collection: system.sound.devices
      where: {name: "{mic}", kind: input, muted: false, volume: {op: approx, value: "{level}", tolerance: 3}}

  - id: fix_silent_device
    text:
      - 'I plugged in {dev} but hear nothing. Make it the output device and unmute it.'
      - macos: 'In Audio MIDI Setup, use {dev} for sound output and untick its Mute box.'
        windows: 'In Sound settings, choose {dev} as the output and unmute it.'
        linux: 'In Volume Control, set {dev} as the fallback output and turn off its mute.'
    slots:
      dev: {pool: audio_outputs}
      builtin: {values: [{macos: MacBook Pro Speakers, windows: Speakers (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{builtin}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: true}}
      - {op: state, path: system.sound.output_device, value: "{builtin}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.sound.output_device, value: "{dev}", match: exact}
        - {kind: item, collection: system.sound.devices, where: {name: "{dev}", kind: output, muted: false}}

  - id: channel_balance
    text:
      - macos: 'In Audio MIDI Setup, select {dev} and on its Output tab set the left channel to {split.left}% and the right channel to {split.right}%.'
        windows: 'In Sound settings, open the properties of {dev} and set Left channel to {split.left} and Right channel to {split.right}.'
        linux: 'In Volume Control''s Output Devices tab, unlock the channels of {dev} and set Front Left to {split.left}% and Front Right to {split.right}%.'
      - 'I hear better on one side. Set {dev} to {split.left}% on the left channel and {split.right}% on the right.'
    slots:
      dev: {pool: audio_headsets}
      split: {pool: channel_splits}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 80, muted: false, left_volume: 80, right_volume: 80}}
    checker:
      kind: item
      collection: system.sound.devices
      where:
        name: "{dev}"
        kind: output
        left_volume: {op: approx, value: "{split.left}", tolerance: 3}
        right_volume: {op: approx, value: "{split.right}", tolerance: 3}

  - id: speaker_layout
    text:
      - macos: 'In Audio MIDI Setup, select {iface}, click Configure Speakers… and set it up as {layout.mac}.'
        windows: 'From Sound settings, open More sound settings, select {iface} on the Playback tab, click Configure and choose {layout.win}.'
        linux: 'In Volume Control''s Configuration tab, set the profile of {iface} to {layout.pa}.'
      - 'I''ve connected a {layout.word} speaker system to {iface}. Change its speaker configuration from stereo to match.'
    slots:
      iface: {pool: surround_interfaces}
      layout: {pool: speaker_layouts}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{iface}", kind: output, volume: 60, muted: false, speakers: stereo}}
    checker:
      kind: item
      collection: system.sound.devices
      where: {name: "{iface}", kind: output, speakers: "{layout.value}"}

  - id: switch_output_and_volume
    text:
      - 'Play sound through {dev} and set its volume to {level}%.'
      - macos: 'In Audio MIDI Setup, make {dev} the sound output device and set its Master volume to {frac:.2f} ({level}%).'
        windows: 'In Sound settings, pick {dev} as the output device, then set the volume to {level}.'
        linux: 'In Volume Control, set {dev} as the fallback output and drag its slider to {level}%.'
      - 'Can you switch the output to {dev} in {app} and put it at {level}% volume?'
    slots:
      dev: {pool: audio_outputs}
      level: {pool: device_levels}
      frac: {derive: "level / 100"}
      builtin: {values: [{macos: MacBook Pro Speakers, windows: Speakers (Realtek(R) Audio), linux: Built-in Audio Analog Stereo}], hidden: true}
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{builtin}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: false}}
      - {op: state, path: system.sound.output_device, value: "{builtin}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: system.sound.output_device, value: "{dev}", match: exact}
        - {kind: item, collection: system.sound.devices, where: {name: "{dev}", kind: output, volume: {op: approx, value: "{level}", tolerance: 3}}}

  - id: default_mic_level
    text:
      - 'Whatever microphone is currently the default input, set its input level to {level}%.'
      - 'Find out which input device {app} has as the default and turn its level to {level}%; leave the other microphones alone.'
    slots:
      level: {pool: mic_levels}
      mic: {pool: audio_inputs, hidden: true}
      other: {pool: audio_inputs, hidden: true}
    distinct: [[mic, other]]
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{other}", kind: input, volume: 50, muted: false}}
      - {op: state, path: system.sound.input_device, value: "{mic}"}
    checker:
      kind: all
      checks:
        - {kind: item, collection: system.sound.devices, where: {name: "{mic}", kind: input, volume: {op: approx, value: "{level}", tolerance: 3}}}
        - {kind: item, collection: system.sound.devices, where: {name: "{other}", kind: input, volume: 50}}

  - id: report_output_device
    text:
      - 'Check in {app} which device sound is playing through right now, and write just its name into {file} {folder.where}.'
      - 'I can''t tell where my audio is going. Look up the current output device and save its name in a text file called {file} {folder.where}.'
    slots:
      file: {pool: answer_files}
      folder: {pool: answer_folders}
      dev: {pool: audio_outputs, hidden: true}
      other: {pool: audio_outputs, hidden: true}
    distinct: [[dev, other]]
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{dev}", kind: output, volume: 50, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{other}", kind: output, volume: 50, muted: false}}
      - {op: state, path: system.sound.output_device, value: "{dev}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{folder.dir}/{file}", contains: "{dev}"}
        - {kind: file_content, path: "~/{folder.dir}/{file}", not_contains: "{other}"}

  - id: report_input_device
    text:
      - 'Which microphone is the default input? Write its name into {file} {folder.where}.'
      - 'Look in {app} to see which input device is in use and note its name in {folder.dir}/{file}.'
    slots:
      file: {values: [microphone.txt, mic-check.txt, input-device.txt, recording-setup.txt]}
      folder: {pool: answer_folders}
      mic: {pool: audio_inputs, hidden: true}
      other: {pool: audio_inputs, hidden: true}
    distinct: [[mic, other]]
    setup:
      - {op: item, collection: system.sound.devices, value: {name: "{mic}", kind: input, volume: 60, muted: false}}
      - {op: item, collection: system.sound.devices, value: {name: "{other}", kind: input, volume: 60, muted: false}}
      - {op: state, path: system.sound.input_device, value: "{mic}"}
    checker:
      kind: all
      checks:
        - {kind: file_content, path: "~/{folder.dir}/{file}", contains: "{mic}"}
        - {kind: file_content, path: "~/{folder.dir}/{file}", not_contains: "{other}"}
