# Row 10: Photos (macOS) / Photos (Windows) / Shotwell.
#
# Words differ by app: a favorite is Photos' heart (Favorites) on macOS and Windows and
# Shotwell's Flag on Linux; an album is an album in both Photos apps and a tag in
# Shotwell (Shotwell has no albums; a tag groups photos the same way); deleting moves a
# photo to Recently Deleted (macOS), the Recycle Bin (Windows) or Shotwell's Trash.
# Every photo in the library is also a file under ~/Pictures.
#
# State the checkers and setups use (the simulated desktop implements it):
#   files                          photo files ('~/Pictures/beach-sunset.jpg') and exports
#   photos.library                 list of photos: {name (file name, 'beach-sunset.jpg'),
#                                  favorite (bool: heart / Shotwell flag), rotation (int, degrees
#                                  clockwise from the original: 0|90|180|270), crop (null|square|
#                                  16:9|4:3: the aspect ratio of a saved crop)}
#   photos.albums                  list of {name (str), items (list of photo names)}; Shotwell tags
#   photos.trash                   list of {name}: photos deleted from the library but recoverable
#                                  (Recently Deleted, Recycle Bin, Shotwell's Trash)
#   photos.slideshow.playing       bool: a slideshow is running
#   photos.slideshow.source        str: the album (tag) the slideshow plays
#   system.desktop.wallpaper       str: path of the desktop picture ('~/Pictures/beach-sunset.jpg'),
#                                  as system_settings.yaml defines it
app: photos

pools:
  library_photos: [beach-sunset.jpg, family-dinner.jpg, cat-sleeping.jpg, mountain-trail.jpg, birthday-cake.jpg, city-skyline.jpg, garden-tulips.jpg, lake-kayak.jpg, wedding-toast.jpg, snowy-cabin.jpg]
  photo_turns:
    - {value: 90, label: 90 degrees clockwise}
    - {value: 270, label: 90 degrees counterclockwise}
    - {value: 180, label: upside down (180 degrees)}
  crop_ratios:
    - {value: square, label: {macos: Square, windows: Square, linux: Square}}
    - {value: '16:9', label: {macos: '16:9', windows: '16:9', linux: 'HD Video (16:9)'}}
    - {value: '4:3', label: {macos: '4:3', windows: '4:3', linux: 'SD Video (4:3)'}}
  export_folders: [Desktop, Documents, Downloads]
  import_batches:
    - {folder: Lisbon Trip, a: tram-28.jpg, b: belem-tower.jpg}
    - {folder: Camping 2026, a: campfire.jpg, b: tent-at-dawn.jpg}
    - {folder: Grandma Visit, a: porch-swing.jpg, b: apple-pie.jpg}
    - {folder: Team Offsite, a: group-photo.jpg, b: whiteboard-session.jpg}
    - {folder: Beach Week, a: sandcastle.jpg, b: pier-at-night.jpg}
    - {folder: Snow Day, a: snowman.jpg, b: sled-hill.jpg}

templates:
  - id: favorite_photo
    revision: 2
    text:
      - macos: 'Mark {photo} as a favorite in Photos by clicking its heart.'
        windows: 'Add {photo} to your favorites in Photos by clicking its heart.'
        linux: 'Flag {photo} in Shotwell (select it and choose Flag in the Photos menu) so it counts as a favorite.'
      - default: 'I love the shot {photo}. Make it a favorite in {app} and leave the other photos as they are.'
        linux: 'I love the shot {photo}. Flag it in {app} and leave the other photos as they are.'
    slots:
      photo: {pool: library_photos}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: true, rotation: 0, crop: null}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{photo}", favorite: true}}
        - {kind: item, collection: photos.library, where: {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}}
        - {kind: item, collection: photos.library, where: {name: IMG_3187.jpg, favorite: true, rotation: 0, crop: null}}
        - {kind: item, collection: photos.library, where: {}, count: 3}

  - id: unfavorite_photo
    text:
      - macos: 'The photo {photo} shouldn''t be in Favorites anymore. Click its heart again in Photos to unfavorite it.'
        windows: 'The photo {photo} shouldn''t be in Favorites anymore. Click its heart again in Photos to remove it from favorites.'
        linux: 'The photo {photo} shouldn''t be flagged anymore. Unflag it in Shotwell.'
      - default: 'Take {photo} out of my favorites in {app}, but keep the photo itself.'
        linux: 'Remove the flag from {photo} in {app}, but keep the photo itself.'
    slots:
      photo: {pool: library_photos}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: true, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: true, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: false, rotation: 0, crop: null}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{photo}", favorite: false}}
        - {kind: item, collection: photos.library, where: {name: IMG_2041.jpg, favorite: true}}

  - id: rotate_photo
    text:
      - 'The photo {photo} came out the wrong way round. Rotate it {turn.label} in {app}.'
      - macos: 'Select {photo} in Photos and use Image > Rotate until it is turned {turn.label} from how it looks now.'
        windows: 'Open {photo} in Photos and use the Rotate button until it is turned {turn.label} from how it looks now; save the change.'
        linux: 'Select {photo} in Shotwell and use Rotate Right or Rotate Left until it is turned {turn.label} from how it looks now.'
    slots:
      photo: {pool: library_photos}
      turn: {pool: photo_turns}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{photo}", rotation: "{turn.value}"}}
        - {kind: item, collection: photos.library, where: {name: IMG_2041.jpg, rotation: 0}}

  - id: crop_to_ratio
    text:
      - 'Crop {photo} to a {ratio.value} shape in {app} and keep the edit.'
      - macos: 'Edit {photo} in Photos, open Crop, choose the {ratio.label} aspect ratio, and click Done.'
        windows: 'Open {photo} in Photos, click Edit, pick the {ratio.label} aspect ratio in Crop, and save the photo.'
        linux: 'Open {photo} in Shotwell, click Crop, pick {ratio.label} as the constraint, and apply the crop.'
    slots:
      photo: {pool: library_photos}
      ratio: {pool: crop_ratios}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
    checker: {kind: item, collection: photos.library, where: {name: "{photo}", crop: "{ratio.value}"}}

  - id: create_album
    text:
      - macos: 'Create a new album called "{album}" in Photos that holds {first} and {second}.'
        windows: 'Create a new album called "{album}" in Photos and add {first} and {second} to it.'
        linux: 'In Shotwell, tag both {first} and {second} with a new tag "{album}" (select them and use Add Tags).'
      - default: 'Group {first} and {second} together in a new album, "{album}", in {app} so I can find them later.'
        linux: 'Group {first} and {second} together under a new tag, "{album}", in {app} so I can find them later.'
    slots:
      album: {pool: albums_photos}
      first: {pool: library_photos}
      second: {pool: library_photos}
    distinct: [[first, second]]
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{first}", favorite: false, rotation: 0, crop: null}
          - {name: "{second}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: []}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: "{first}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: "{second}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: IMG_2041.jpg}}, present: false}

  - id: add_to_album
    text:
      - macos: 'Add {photo} to the existing "{album}" album in Photos.'
        windows: 'Add {photo} to the "{album}" album you already have in Photos.'
        linux: 'Add the existing "{album}" tag to {photo} in Shotwell.'
      - default: 'The photo {photo} belongs with the rest of the "{album}" album. Put it there in {app} without removing anything else.'
        linux: 'The photo {photo} belongs with the rest of the photos tagged "{album}". Tag it that way in {app} without removing anything else.'
    slots:
      photo: {pool: library_photos}
      album: {pool: albums_photos}
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: [{name: "{album}", items: [IMG_2041.jpg]}]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: "{photo}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: IMG_2041.jpg}}}

  - id: remove_from_album
    text:
      - macos: 'Remove {photo} from the "{album}" album in Photos, but keep it in the library.'
        windows: 'Remove {photo} from the "{album}" album in Photos, but don''t delete the photo itself.'
        linux: 'Remove the "{album}" tag from {photo} in Shotwell; the photo stays in the library.'
      - default: 'The photo {photo} ended up in the "{album}" album by mistake. Take it out of there in {app} without deleting it.'
        linux: 'The photo {photo} got the "{album}" tag by mistake. Take that tag off it in {app} without deleting the photo.'
    slots:
      photo: {pool: library_photos}
      album: {pool: albums_photos}
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: [{name: "{album}", items: ["{photo}", IMG_2041.jpg]}]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: not_contains, value: "{photo}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{album}", items: {op: contains, value: IMG_2041.jpg}}}
        - {kind: item, collection: photos.library, where: {name: "{photo}"}}

  - id: rename_album
    text:
      - macos: 'Rename the "{album}" album in Photos to "{new_name}".'
        windows: 'Rename the "{album}" album in Photos to "{new_name}".'
        linux: 'Rename the "{album}" tag in Shotwell''s sidebar to "{new_name}".'
      - default: 'I''d rather call the "{album}" album "{new_name}". Change its name in {app}; the photos in it stay.'
        linux: 'I''d rather call the "{album}" tag "{new_name}". Change its name in {app}; the photos keep it.'
    slots:
      album: {pool: albums_photos}
      new_name: {pool: albums_photos}
    distinct: [[album, new_name]]
    setup:
      - op: state
        path: photos.library
        value:
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: [{name: "{album}", items: [IMG_2041.jpg, IMG_3187.jpg]}]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{new_name}", items: [IMG_2041.jpg, IMG_3187.jpg]}}
        - {kind: item, collection: photos.albums, where: {name: "{album}"}, present: false}

  - id: delete_album
    text:
      - macos: 'Delete the "{album}" album in Photos. The photos in it must stay in the library.'
        windows: 'Delete the "{album}" album in Photos. The photos in it must stay in the library.'
        linux: 'Delete the "{album}" tag in Shotwell. The photos that had it must stay in the library.'
      - 'I don''t need the "{album}" grouping anymore. Get rid of it in {app} without deleting any photos.'
    slots:
      album: {pool: albums_photos}
      photo: {pool: library_photos, hidden: true}
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: [{name: "{album}", items: ["{photo}", IMG_2041.jpg]}]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{album}"}, present: false}
        - {kind: item, collection: photos.library, where: {name: "{photo}"}}
        - {kind: item, collection: photos.library, where: {name: IMG_2041.jpg}}

  - id: delete_photo
    revision: 2
    text:
      - macos: 'Delete {photo} from the Photos library (it goes to Recently Deleted).'
        windows: 'Delete {photo} with Photos (it goes to the {os.trash}).'
        linux: 'Move {photo} to Shotwell''s Trash.'
      - 'The photo {photo} is a blurry shot I don''t want. Delete it in {app}; leave the other photos alone.'
    slots:
      photo: {pool: library_photos}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.trash, value: []}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{photo}"}, present: false}
        - {kind: item, collection: photos.trash, where: {name: "{photo}"}}
        - {kind: item, collection: photos.library, where: {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}}
        - {kind: item, collection: photos.library, where: {}, count: 1}
        - {kind: item, collection: photos.trash, where: {}, count: 1}

  - id: export_photo
    text:
      - macos: 'Export {photo} from Photos (File > Export > Export 1 Photo) to the {folder} folder, keeping its name.'
        windows: 'Open {photo} in Photos and use Save as to put a copy named {photo} in the {folder} folder.'
        linux: 'Export {photo} from Shotwell (File > Export) into the {folder} folder, keeping its name.'
      - 'I want to attach {photo} to an email. Get a copy of it out of {app} into my {folder} folder, named {photo}.'
    slots:
      photo: {pool: library_photos}
      folder: {pool: export_folders}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
    checker: {kind: file_exists, path: "~/{folder}/{photo}"}

  - id: import_folder
    text:
      - macos: 'Import the photos in the "{batch.folder}" folder in Downloads into Photos (File > Import).'
        windows: 'Add the "{batch.folder}" folder in Downloads to Photos so its pictures show up in the gallery.'
        linux: 'Import the "{batch.folder}" folder in Downloads into Shotwell (File > Import From Folder).'
      - 'My "{batch.folder}" pictures are still sitting in Downloads. Bring that folder into {app} so {batch.a} and {batch.b} show up in the library.'
    slots:
      batch: {pool: import_batches}
    setup:
      - {op: file, path: "~/Downloads/{batch.folder}/{batch.a}", content: ""}
      - {op: file, path: "~/Downloads/{batch.folder}/{batch.b}", content: ""}
      - {op: state, path: photos.library, value: [{name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{batch.a}"}}
        - {kind: item, collection: photos.library, where: {name: "{batch.b}"}}

  - id: album_slideshow
    text:
      - macos: 'Play a slideshow of the "{album}" album in Photos (File > Play Slideshow) and leave it running.'
        windows: 'Open the "{album}" album in Photos and start a slideshow of it; leave it running.'
        linux: 'Show only the photos tagged "{album}" in Shotwell and start a slideshow of them (View > Slideshow); leave it running.'
      - 'Put the "{album}" photos up as a slideshow in {app} for the guests, and keep it playing.'
    slots:
      album: {pool: albums_photos}
    setup:
      - op: state
        path: photos.library
        value:
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_4410.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: [{name: "{album}", items: [IMG_2041.jpg, IMG_3187.jpg]}]}
      - {op: state, path: photos.slideshow, value: {playing: false, source: null}}
    checker:
      kind: all
      checks:
        - {kind: state, path: photos.slideshow.playing, value: true}
        - {kind: state, path: photos.slideshow.source, value: "{album}"}

  - id: set_as_wallpaper
    text:
      - macos: 'Make {photo} my desktop wallpaper straight from Photos (Share > Set Wallpaper).'
        windows: 'Make {photo} my desktop background straight from Photos (Set as > Set as background).'
        linux: 'Make {photo} my desktop background straight from Shotwell (File > Set as Desktop Background).'
      - 'Use {photo} as the desktop picture. Do it from {app}, not from {os.settings}.'
    slots:
      photo: {pool: library_photos}
    setup:
      - {op: file, path: "~/Pictures/{photo}", content: ""}
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: system.desktop.wallpaper, value: default}
    checker: {kind: state, path: system.desktop.wallpaper, value: "~/Pictures/{photo}"}

  - id: move_between_albums
    text:
      - macos: 'The photo {photo} is in the "{src}" album but belongs in "{dst}". Add it to "{dst}" and remove it from "{src}" in Photos.'
        windows: 'The photo {photo} is in the "{src}" album but belongs in "{dst}". Add it to "{dst}" and remove it from "{src}" in Photos.'
        linux: 'The photo {photo} is tagged "{src}" but should be tagged "{dst}". Swap the tags in Shotwell.'
      - default: 'Move {photo} from the "{src}" album to the "{dst}" album in {app}; nothing gets deleted.'
        linux: 'Retag {photo} in {app}: drop "{src}", add "{dst}". Nothing gets deleted.'
    slots:
      photo: {pool: library_photos}
      src: {pool: albums_photos}
      dst: {pool: albums_photos}
    distinct: [[src, dst]]
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{photo}", favorite: false, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: false, rotation: 0, crop: null}
      - op: state
        path: photos.albums
        value:
          - {name: "{src}", items: ["{photo}", IMG_2041.jpg]}
          - {name: "{dst}", items: [IMG_3187.jpg]}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.albums, where: {name: "{dst}", items: {op: contains, value: "{photo}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{src}", items: {op: not_contains, value: "{photo}"}}}
        - {kind: item, collection: photos.albums, where: {name: "{src}", items: {op: contains, value: IMG_2041.jpg}}}
        - {kind: item, collection: photos.library, where: {name: "{photo}"}}

  - id: album_of_favorites
    text:
      - macos: 'Make a new album called "{album}" in Photos with exactly the photos that are in my Favorites.'
        windows: 'Make a new album called "{album}" in Photos with exactly the photos I have marked as favorites.'
        linux: 'Give every flagged photo in Shotwell the tag "{album}", and no other photos.'
      - default: 'Collect all of my favorite photos, and only those, in a new album "{album}" in {app}.'
        linux: 'Every photo I flagged in {app}, and only those, should get the new tag "{album}".'
    slots:
      album: {pool: albums_photos}
      fav_a: {pool: library_photos, hidden: true}
      fav_b: {pool: library_photos, hidden: true}
    distinct: [[fav_a, fav_b]]
    setup:
      - op: state
        path: photos.library
        value:
          - {name: "{fav_a}", favorite: true, rotation: 0, crop: null}
          - {name: IMG_2041.jpg, favorite: false, rotation: 0, crop: null}
          - {name: "{fav_b}", favorite: true, rotation: 0, crop: null}
          - {name: IMG_3187.jpg, favorite: false, rotation: 0, crop: null}
          - {name: IMG_4410.jpg, favorite: false, rotation: 0, crop: null}
      - {op: state, path: photos.albums, value: []}
    checker: {kind: item, collection: photos.albums, where: {name: "{album}", items: ["{fav_a}", "{fav_b}"]}}
