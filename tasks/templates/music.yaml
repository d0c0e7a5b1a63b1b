# Row 11: Music / Media Player / Rhythmbox.
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                         audio files on disk ('~/Downloads/Album Rips/01 Midnight Harbor.mp3')
#   music.library                 list of songs in the library: {title, artist, album} (str each)
#   music.playlists               list of user playlists: {name: str, songs: list of song titles}
#                                 (an item check with `songs: [..]` compares the set of titles)
#   music.now_playing.title       str: title of the current song (null when nothing is loaded)
#   music.now_playing.artist      str
#   music.now_playing.album       str
#   music.now_playing.playlist    str or null: the playlist playback was started from
#   music.playback_state          str: "playing", "paused" or "stopped"
#   music.shuffle                 bool
#   music.repeat                  str: "off", "all" or "one"
#   music.volume                  int, 0-100: the app's own volume slider, not the system volume
#   system.sound.output_volume    int, 0-100: the system volume, as system_settings.yaml defines it
#   music.queue                   list of upcoming songs (Up Next / Play queue): {title, artist}
app: music

pools:
  # Invented albums; the first track of each is the matching song of the shared `songs` pool.
  albums:
    - {album: Coastal Lights, artist: The Lanterns, tracks: [Midnight Harbor, Lighthouse Keeper, Salt and Static]}
    - {album: Skylines, artist: Nova Reed, tracks: [Paper Planes at Dawn, Rooftop Radio, City of Kites]}
    - {album: Harvest Moon, artist: Juniper Lane, tracks: [Copper Fields, Barn Dance Lights, October Letters]}
    - {album: Northbound, artist: Echo Valley, tracks: [Glass Rivers, Pine Needle Road, Aurora Motel]}
    - {album: Afterglow, artist: Circuit Hearts, tracks: [Neon Rain, Static Bloom, Late Night Arcade]}
    - {album: Quiet Rooms, artist: Lena Hart, tracks: [Blue Hour, Kitchen Light, Window Seat]}
  import_folders: [Album Rips, New Music, Concert Bootlegs, Vinyl Transfers, Band Demos, Soundtracks]
  new_playlist_names: [Sunday Brunch, Late Night Drive, Study Beats, Summer 2027, Gym Hits, Wedding Dance]

templates:
  - id: create_playlist_with_songs
    text:
      - macos: 'In Music, make a new playlist called "{playlist}" (File > New > Playlist) and add "{first.title}" by {first.artist} and "{second.title}" by {second.artist} to it.'
        windows: 'In Media Player, create a new playlist named "{playlist}" and add "{first.title}" by {first.artist} and "{second.title}" by {second.artist} to it.'
        linux: 'In Rhythmbox, create a new playlist named "{playlist}" and add "{first.title}" by {first.artist} and "{second.title}" by {second.artist} to it.'
      - 'I want a playlist named "{playlist}" in {app} with exactly two songs: "{first.title}" and "{second.title}". Can you set it up?'
      - 'Put "{first.title}" ({first.artist}) and "{second.title}" ({second.artist}) together in a brand-new {app} playlist called "{playlist}".'
    slots:
      playlist: {pool: playlists}
      first: {pool: songs}
      second: {pool: songs}
    distinct: [[first, second]]
    setup:
      - {op: item, collection: music.library, value: {title: "{first.title}", artist: "{first.artist}", album: "{first.album}"}}
      - {op: item, collection: music.library, value: {title: "{second.title}", artist: "{second.artist}", album: "{second.album}"}}
    checker:
      kind: item
      collection: music.playlists
      where: {name: "{playlist}", songs: ["{first.title}", "{second.title}"]}

  - id: add_song_to_playlist
    text:
      - 'Add "{song.title}" by {song.artist} to my "{playlist}" playlist in {app}.'
      - macos: 'Control-click "{song.title}" in the Music library, choose Add to Playlist, and put it in "{playlist}".'
        windows: 'In Media Player, right-click "{song.title}" in the music library, choose Add to, and add it to the "{playlist}" playlist.'
        linux: 'In Rhythmbox, right-click "{song.title}" in the Music library, choose Add to Playlist, and pick "{playlist}".'
      - 'My "{playlist}" playlist in {app} is missing "{song.title}" ({song.artist}). Please add it without removing anything else.'
    slots:
      song: {pool: songs}
      playlist: {pool: playlists}
      existing: {pool: songs, hidden: true}
    distinct: [[song, existing]]
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.library, value: {title: "{existing.title}", artist: "{existing.artist}", album: "{existing.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: ["{existing.title}"]}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{song.title}"}}}
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{existing.title}"}}}

  - id: remove_song_from_playlist
    text:
      - 'Take "{album.tracks.1}" out of the "{playlist}" playlist in {app}, but leave the song in the library.'
      - macos: 'Open the "{playlist}" playlist in Music, select "{album.tracks.1}" and remove it from the playlist (not from the library).'
        windows: 'Open the "{playlist}" playlist in Media Player and remove "{album.tracks.1}" from it; keep the song in the music library.'
        linux: 'Open the "{playlist}" playlist in Rhythmbox, right-click "{album.tracks.1}" and choose Remove from Playlist.'
      - 'I''m tired of hearing "{album.tracks.1}" in "{playlist}". Remove just that song from the playlist in {app}.'
    slots:
      album: {pool: albums}
      playlist: {pool: playlists}
    setup:
      - {op: item, collection: music.library, value: {title: "{album.tracks.0}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.1}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.2}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: ["{album.tracks.0}", "{album.tracks.1}", "{album.tracks.2}"]}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: ["{album.tracks.0}", "{album.tracks.2}"]}}
        - {kind: item, collection: music.library, where: {title: "{album.tracks.1}"}}

  - id: rename_playlist
    text:
      - 'Rename the {app} playlist "{old}" to "{new}".'
      - 'Can you change the name of my "{old}" playlist in {app}? Call it "{new}" instead.'
      - macos: 'In the Music sidebar, click the "{old}" playlist''s name and change it to "{new}".'
        windows: 'In Media Player, open Playlists, choose Rename for "{old}" and call it "{new}".'
        linux: 'In the Rhythmbox side pane, right-click the "{old}" playlist, choose Rename and type "{new}".'
    slots:
      old: {pool: playlists}
      new: {pool: new_playlist_names}
      song: {pool: songs, hidden: true}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{old}", songs: ["{song.title}"]}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.playlists, where: {name: "{new}", songs: ["{song.title}"]}}
        - {kind: item, collection: music.playlists, where: {name: "{old}"}, present: false}

  - id: delete_playlist
    text:
      - 'Delete the "{playlist}" playlist from {app}. The songs in it should stay in the library.'
      - 'I don''t use "{playlist}" anymore; remove that playlist in {app} (only the playlist, not its songs).'
    slots:
      playlist: {pool: playlists}
      song: {pool: songs, hidden: true}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: ["{song.title}"]}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.playlists, where: {name: "{playlist}"}, present: false}
        - {kind: item, collection: music.library, where: {title: "{song.title}"}}

  - id: play_song
    text:
      - 'Play "{song.title}" by {song.artist} in {app}.'
      - 'Find the song "{song.title}" in my {app} library and start playing it.'
      - 'I''d like to hear {song.artist}''s "{song.title}" from the album {song.album}. Put it on in {app}.'
    slots:
      song: {pool: songs}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: state, path: music.playback_state, value: stopped}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.now_playing.title, value: "{song.title}"}
        - {kind: state, path: music.now_playing.artist, value: "{song.artist}"}
        - {kind: state, path: music.playback_state, value: playing}

  - id: play_album
    text:
      - 'Play the album {album.album} by {album.artist} in {app}, starting from its first track.'
      - 'Open the {album.artist} album "{album.album}" in {app} and play it from the top.'
    slots:
      album: {pool: albums}
    setup:
      - {op: item, collection: music.library, value: {title: "{album.tracks.0}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.1}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.2}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: state, path: music.playback_state, value: stopped}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.now_playing.album, value: "{album.album}"}
        - {kind: state, path: music.now_playing.title, value: "{album.tracks.0}"}
        - {kind: state, path: music.playback_state, value: playing}

  - id: shuffle_playlist
    text:
      - 'Shuffle my "{playlist}" playlist in {app}.'
      - 'Turn on shuffle in {app} and start playing the "{playlist}" playlist.'
      - 'Play "{playlist}" in random order using {app}.'
    slots:
      playlist: {pool: playlists}
      song: {pool: songs, hidden: true}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: ["{song.title}"]}}
      - {op: state, path: music.shuffle, value: false}
      - {op: state, path: music.playback_state, value: stopped}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.shuffle, value: true}
        - {kind: state, path: music.now_playing.playlist, value: "{playlist}"}
        - {kind: state, path: music.playback_state, value: playing}

  - id: repeat_playlist
    text:
      - 'Play the "{playlist}" playlist in {app} and set it to repeat, so it starts over when it ends.'
      - macos: 'Start the "{playlist}" playlist in Music and choose Controls > Repeat > All.'
        windows: 'Start the "{playlist}" playlist in Media Player and switch the Repeat button to Repeat all.'
        linux: 'Start the "{playlist}" playlist in Rhythmbox and turn on the Repeat toggle.'
    slots:
      playlist: {pool: playlists}
      song: {pool: songs, hidden: true}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: ["{song.title}"]}}
      - {op: state, path: music.repeat, value: "off"}
      - {op: state, path: music.playback_state, value: stopped}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.repeat, value: all}
        - {kind: state, path: music.now_playing.playlist, value: "{playlist}"}
        - {kind: state, path: music.playback_state, value: playing}

  - id: set_volume
    revision: 2
    text:
      - 'Set the volume slider in {app} to about {level}%.'
      - 'The music is too loud. Bring {app}''s own volume down to roughly {level} percent (leave the system volume alone).'
    slots:
      level: {pool: volume_levels}
    setup:
      - {op: state, path: music.volume, value: 100}
      - {op: state, path: system.sound.output_volume, value: 60}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.volume, op: approx, value: "{level}", tolerance: 5}
        - {kind: state, path: system.sound.output_volume, value: 60}

  - id: play_next_in_queue
    text:
      - macos: 'While the current song plays, Control-click "{song.title}" in Music and choose Play Next so it comes up after this one.'
        windows: 'While the current song plays, right-click "{song.title}" in Media Player and choose Play next so it comes up after this one.'
        linux: 'In Rhythmbox, right-click "{song.title}" and choose Add to Play Queue so it plays after the current song.'
      - 'Queue up "{song.title}" by {song.artist} in {app} to play after the song that''s on now, without interrupting it.'
    slots:
      song: {pool: songs}
      current: {pool: songs, hidden: true}
    distinct: [[song, current]]
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.library, value: {title: "{current.title}", artist: "{current.artist}", album: "{current.album}"}}
      - {op: state, path: music.now_playing.title, value: "{current.title}"}
      - {op: state, path: music.now_playing.artist, value: "{current.artist}"}
      - {op: state, path: music.playback_state, value: playing}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.queue, where: {title: "{song.title}"}}
        - {kind: state, path: music.now_playing.title, value: "{current.title}"}
        - {kind: state, path: music.playback_state, value: playing}

  - id: remove_from_queue
    text:
      - macos: 'Open Up Next in Music and remove "{song.title}" from the list of upcoming songs.'
        windows: 'Open the Play queue in Media Player and remove "{song.title}" from it.'
        linux: 'Open the Play Queue in Rhythmbox and remove "{song.title}" from it.'
      - 'I don''t want "{song.title}" to play next after all. Take it out of the {app} queue and leave the other queued song.'
    slots:
      song: {pool: songs}
      other: {pool: songs, hidden: true}
    distinct: [[song, other]]
    setup:
      - {op: item, collection: music.queue, value: {title: "{song.title}", artist: "{song.artist}"}}
      - {op: item, collection: music.queue, value: {title: "{other.title}", artist: "{other.artist}"}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.queue, where: {title: "{song.title}"}, present: false}
        - {kind: item, collection: music.queue, where: {title: "{other.title}"}}

  - id: pause_song
    text:
      - 'Pause "{song.title}" in {app}; don''t skip to another song.'
      - 'I have to take a call. Pause the song that {app} is playing right now ("{song.title}").'
    slots:
      song: {pool: songs}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: state, path: music.now_playing.title, value: "{song.title}"}
      - {op: state, path: music.now_playing.artist, value: "{song.artist}"}
      - {op: state, path: music.playback_state, value: playing}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.playback_state, value: paused}
        - {kind: state, path: music.now_playing.title, value: "{song.title}"}

  - id: import_folder
    text:
      - macos: 'Import the songs in the "{folder}" folder in Downloads (one of them is "{song.title}") into the Music library with File > Import.'
        windows: 'Add the "{folder}" folder in Downloads, which holds "{song.title}" and other songs, to Media Player''s music library (Settings > Music library locations > Add folder).'
        linux: 'Use Import in Rhythmbox to bring the "{folder}" folder from Downloads, with "{song.title}" in it, into the library.'
      - 'There are new songs in Downloads/{folder}, including "{song.title}". Get them into my {app} library.'
    slots:
      folder: {pool: import_folders}
      song: {pool: songs}
    setup:
      - {op: file, path: "~/Downloads/{folder}/01 {song.title}.mp3", content: ""}
    checker: {kind: item, collection: music.library, where: {title: "{song.title}", artist: "{song.artist}"}}

  - id: add_now_playing_to_playlist
    text:
      - 'Add the song that''s playing in {app} right now to my "{playlist}" playlist.'
      - 'I love what''s on right now. Save the song {app} is playing into the "{playlist}" playlist.'
    slots:
      playlist: {pool: playlists}
      song: {pool: songs, hidden: true}
    setup:
      - {op: item, collection: music.library, value: {title: "{song.title}", artist: "{song.artist}", album: "{song.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: []}}
      - {op: state, path: music.now_playing.title, value: "{song.title}"}
      - {op: state, path: music.now_playing.artist, value: "{song.artist}"}
      - {op: state, path: music.playback_state, value: playing}
    checker: {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{song.title}"}}}

  - id: add_album_to_playlist
    text:
      - 'Add every track from the album {album.album} by {album.artist} to the "{playlist}" playlist in {app}.'
      - 'Put the whole "{album.album}" album ({album.artist}) into my {app} playlist "{playlist}".'
    slots:
      album: {pool: albums}
      playlist: {pool: playlists}
    setup:
      - {op: item, collection: music.library, value: {title: "{album.tracks.0}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.1}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.2}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.playlists, value: {name: "{playlist}", songs: []}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{album.tracks.0}"}}}
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{album.tracks.1}"}}}
        - {kind: item, collection: music.playlists, where: {name: "{playlist}", songs: {op: contains, value: "{album.tracks.2}"}}}

  - id: shuffle_artist
    text:
      - 'Shuffle all of my songs by {album.artist} in {app}.'
      - 'Play {album.artist} in {app} with shuffle turned on, so their songs come in random order.'
    slots:
      album: {pool: albums}
    setup:
      - {op: item, collection: music.library, value: {title: "{album.tracks.0}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.1}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: item, collection: music.library, value: {title: "{album.tracks.2}", artist: "{album.artist}", album: "{album.album}"}}
      - {op: state, path: music.shuffle, value: false}
      - {op: state, path: music.playback_state, value: stopped}
    checker:
      kind: all
      checks:
        - {kind: state, path: music.shuffle, value: true}
        - {kind: state, path: music.now_playing.artist, value: "{album.artist}"}
        - {kind: state, path: music.playback_state, value: playing}
