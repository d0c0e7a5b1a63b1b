# Row 14: Weather (macOS) / Weather (Windows) / GNOME Weather.
#
# State the checkers and setups use (the simulated desktop implements it):
#   weather.locations          list of saved places: {city}
#                                city  str, the city name alone ("Lisbon", no country);
#                                      macOS Weather's location list, Windows Weather's
#                                      Favorites, GNOME Weather's places
#   weather.selected           str, the city whose forecast the main view shows
#   weather.units.temperature  str: celsius | fahrenheit
app: weather

pools:
  temperature_units:
    - {key: celsius, name: Celsius, other: fahrenheit}
    - {key: fahrenheit, name: Fahrenheit, other: celsius}
  us_cities: [Denver, Austin, Seattle, Chicago, Boston, Miami, Phoenix, Nashville]
  itineraries:
    - {name: a rail trip through Central Europe, stops: [Vienna, Prague, Budapest]}
    - {name: a tour of Japan, stops: [Tokyo, Kyoto, Osaka]}
    - {name: a road trip down the Pacific coast, stops: [Seattle, Portland, San Francisco]}
    - {name: a week in Scandinavia, stops: [Oslo, Stockholm, Copenhagen]}
    - {name: a trip around Australia, stops: [Sydney, Melbourne, Brisbane]}
    - {name: a Canada trip, stops: [Toronto, Montreal, Vancouver]}

templates:
  - id: add_city
    text:
      - 'Add {city.name} to the list of places in {app}.'
      - 'I want to keep an eye on the weather in {city.name}, {city.country}. Save it as a location in {app}.'
      - macos: 'Search for {city.name} in Weather and add it to your locations list.'
        windows: 'Search for {city.name} in the Weather app and add it to your Favorites.'
        linux: 'Search for {city.name} in GNOME Weather and add it to your places.'
    slots:
      city: {pool: cities}
    require: ["city.name != 'Reykjavik'"]
    checker: {kind: item, collection: weather.locations, where: {city: "{city.name}"}}

  - id: add_person_city
    text:
      - '{person.first} lives in {person.city}. Add that city to {app} so I can see the weather there.'
      - 'Save {person.city} as a location in {app}; it''s where {person.name} is based.'
    slots:
      person: {pool: people}
    checker: {kind: item, collection: weather.locations, where: {city: "{person.city}"}}

  - id: add_two_cities
    text:
      - 'Add both {a.name} and {b.name} to my saved locations in {app}.'
      - 'Can you save {a.name} and {b.name} in {app}? I want to compare their weather.'
    slots:
      a: {pool: cities}
      b: {pool: cities}
    distinct: [[a, b]]
    require: ["a.name != 'Reykjavik' and b.name != 'Reykjavik'"]
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{a.name}"}}
        - {kind: item, collection: weather.locations, where: {city: "{b.name}"}}

  - id: itinerary_cities
    text:
      - 'I''m planning {trip.name}. Add {trip.stops.0}, {trip.stops.1} and {trip.stops.2} to {app}.'
      - 'Save every stop of {trip.name} in {app}: {trip.stops.0}, {trip.stops.1}, {trip.stops.2}.'
    slots:
      trip: {pool: itineraries}
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{trip.stops.0}"}}
        - {kind: item, collection: weather.locations, where: {city: "{trip.stops.1}"}}
        - {kind: item, collection: weather.locations, where: {city: "{trip.stops.2}"}}

  - id: trip_date_city
    revision: 2
    text:
      - 'This year I fly to {a.name} on {da.text} and to {b.name} on {db.text}. Add only the city of my earlier trip to {app} for now, so I can watch its forecast until then.'
      - 'My two trips this year: {a.name} on {da.text}, {b.name} on {db.text}. Save just the city I visit first in {app}; I will add the other one later.'
    slots:
      a: {pool: cities}
      da: {pool: dates}
      b: {pool: cities}
      db: {pool: dates}
      first: {derive: "a.name if da.iso < db.iso else b.name"}
      later: {derive: "b.name if da.iso < db.iso else a.name"}
    distinct: [[a, b], [da, db]]
    require: ["a.name != 'Reykjavik' and b.name != 'Reykjavik'"]
    # The dates pick the city: the earlier trip's is saved, the later one's is not (yet).
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{first}"}}
        - {kind: item, collection: weather.locations, where: {city: "{later}"}, present: false}

  - id: landmark_city_add
    text:
      - 'I''m visiting the {landmark.name} next month. Add the city it''s in to my {app} locations.'
      - 'Add the city that is home to the {landmark.name} to my saved places in {app}.'
    slots:
      landmark: {pool: landmarks}
    checker: {kind: item, collection: weather.locations, where: {city: "{landmark.city}"}}

  - id: remove_city
    text:
      - 'Remove {a.name} from my locations in {app}. Keep {b.name}.'
      - 'I don''t need the {a.name} forecast anymore. Delete it from {app}, but leave {b.name} saved.'
    slots:
      a: {pool: cities}
      b: {pool: cities}
    distinct: [[a, b]]
    setup:
      - {op: item, collection: weather.locations, value: {city: "{a.name}"}}
      - {op: item, collection: weather.locations, value: {city: "{b.name}"}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{a.name}"}, present: false}
        - {kind: item, collection: weather.locations, where: {city: "{b.name}"}}

  - id: keep_only_city
    text:
      - 'Clean up {app}: remove every saved location except {keep.name}.'
      - 'The only place I still care about is {keep.name}. Delete all the other saved locations in {app}.'
    slots:
      keep: {pool: cities}
      other1: {pool: cities, hidden: true}
      other2: {pool: cities, hidden: true}
    distinct: [[keep, other1, other2]]
    setup:
      - {op: item, collection: weather.locations, value: {city: "{other1.name}"}}
      - {op: item, collection: weather.locations, value: {city: "{keep.name}"}}
      - {op: item, collection: weather.locations, value: {city: "{other2.name}"}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{keep.name}"}}
        - {kind: item, collection: weather.locations, count: 1}

  - id: swap_city
    text:
      - 'I moved from {old.name} to {new.name}. In {app}, replace {old.name} with {new.name} in my locations.'
      - 'Take {old.name} off my {app} locations and add {new.name} instead.'
    slots:
      old: {pool: cities}
      new: {pool: cities}
    distinct: [[old, new]]
    require: ["new.name != 'Reykjavik'"]
    setup:
      - {op: item, collection: weather.locations, value: {city: "{old.name}"}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{old.name}"}, present: false}
        - {kind: item, collection: weather.locations, where: {city: "{new.name}"}}

  - id: remove_duplicate
    text:
      - '{city.name} shows up twice in my {app} locations. Remove the extra copy so it''s listed once.'
      - 'There are two {city.name} entries in {app}. Delete one of them and keep the other.'
    slots:
      city: {pool: cities}
    setup:
      - {op: item, collection: weather.locations, value: {city: "{city.name}"}}
      - {op: item, collection: weather.locations, value: {city: "{city.name}"}}
    checker: {kind: item, collection: weather.locations, where: {city: "{city.name}"}, count: 1}

  - id: show_forecast
    text:
      - 'Show me the forecast for {city.name} in {app}.'
      - 'What''s the weather like in {city.name} today? Open it in {app}.'
    slots:
      city: {pool: cities}
    require: ["city.name != 'Reykjavik'"]
    setup:
      - {op: state, path: weather.selected, value: London}
    checker: {kind: state, path: weather.selected, value: "{city.name}"}

  - id: landmark_weather
    text:
      - 'Is it raining at the {landmark.name}? Bring up the weather for its city in {app}.'
      - 'Open the current weather for the city where the {landmark.name} stands, using {app}.'
    slots:
      landmark: {pool: landmarks}
    setup:
      - {op: state, path: weather.selected, value: Cupertino}
    checker: {kind: state, path: weather.selected, value: "{landmark.city}"}

  - id: switch_saved_city
    text:
      - '{app} is showing {a.name}, and {b.name} is already in my list. Switch the view to the {b.name} forecast without adding it again.'
      - 'Go from the {a.name} forecast to the saved {b.name} one in {app}.'
    slots:
      a: {pool: cities}
      b: {pool: cities}
    distinct: [[a, b]]
    setup:
      - {op: item, collection: weather.locations, value: {city: "{a.name}"}}
      - {op: item, collection: weather.locations, value: {city: "{b.name}"}}
      - {op: state, path: weather.selected, value: "{a.name}"}
    checker:
      kind: all
      checks:
        - {kind: state, path: weather.selected, value: "{b.name}"}
        - {kind: item, collection: weather.locations, where: {city: "{b.name}"}, count: 1}

  - id: add_and_open_city
    text:
      - 'Add {city.name} to {app} and then open its forecast.'
      - 'Save {city.name} as a location in {app} and leave the app on its forecast.'
    slots:
      city: {pool: cities}
    require: ["city.name != 'Reykjavik'"]
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{city.name}"}}
        - {kind: state, path: weather.selected, value: "{city.name}"}

  - id: temperature_unit
    text:
      - 'Make {app} show temperatures in {unit.name}.'
      - macos: 'Open Weather''s settings and change the temperature unit to {unit.name}.'
        windows: 'In the Weather app''s Settings, set Units to {unit.name}.'
        linux: 'Switch GNOME Weather''s temperature unit to {unit.name}.'
    slots:
      unit: {pool: temperature_units}
    setup:
      - {op: state, path: weather.units.temperature, value: "{unit.other}"}
    checker: {kind: state, path: weather.units.temperature, value: "{unit.key}"}

  - id: us_trip_fahrenheit
    text:
      - 'I''m heading to {city} for work. Add it to {app} and switch the temperatures to Fahrenheit so they match the local news.'
      - 'Set {app} up for my {city} trip: save {city} as a location and show temperatures in Fahrenheit.'
    slots:
      city: {pool: us_cities}
    setup:
      - {op: state, path: weather.units.temperature, value: celsius}
    checker:
      kind: all
      checks:
        - {kind: item, collection: weather.locations, where: {city: "{city}"}}
        - {kind: state, path: weather.units.temperature, value: fahrenheit}
