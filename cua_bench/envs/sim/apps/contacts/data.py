"""Contacts content and wording: the card fields, what each look calls them and where it
adds, commits and sorts, the neighbouring field a 'wrong_place' near miss types into,
and the seeded distractor people."""

from __future__ import annotations

import datetime

FIELDS = (
    "first",
    "last",
    "email",
    "phone",
    "company",
    "title",
    "birthday",
    "address",
    "notes",
    "website",
    "nickname",
)
OPTIONAL = ("title", "birthday", "nickname", "website")  # shown in Edit once set or added
MONTHS = [datetime.date(2000, m, 1).strftime("%B") for m in range(1, 13)]
LABELS = {
    "macos": {
        "first": "First",
        "last": "Last",
        "company": "Company",
        "title": "Job Title",
        "phone": "mobile",
        "email": "email",
        "address": "address",
        "birthday": "birthday",
        "nickname": "nickname",
        "website": "URL",
        "notes": "note",
    },
    "windows": {
        "first": "First name",
        "last": "Last name",
        "company": "Company",
        "title": "Job title",
        "phone": "Mobile phone",
        "email": "Personal email",
        "address": "Address",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
        "notes": "Notes",
    },
    "linux": {
        "first": "First name",
        "last": "Last name",
        "company": "Company",
        "title": "Job title",
        "phone": "Phone",
        "email": "Email",
        "address": "Address",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
        "notes": "Note",
    },
}
ADD_FIELD = {  # the control that adds an optional field in Edit mode, per look
    "macos": "Add Field",  # Card > Add Field
    "windows": "+ Other",
    "linux": "New Detail",
}
ADD_LABELS = {  # the optional fields as the Add Field menu names them
    "macos": {
        "title": "Job Title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "URL",
    },
    "windows": {
        "title": "Job title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
    },
    "linux": {
        "title": "Job title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
    },
}
COMMIT = {"macos": "Done", "windows": "Save", "linux": "Done"}
SORT_LABELS = {  # settings value -> option label
    "macos": {"first": "First Name", "last": "Last Name"},
    "windows": {"first": "First name", "last": "Last name"},
    "linux": {"first": "Sort by First Name", "last": "Sort by Surname"},
}
ORDER_LABELS = {
    "macos": {"first": "Before last name", "last": "Following last name"},
    "windows": {"first": "First, last", "last": "Last, first"},
}
# Where a 'wrong_place' near miss types a value: the neighbouring field of the card.
WRONG_FIELD = {
    "phone": "notes",
    "email": "website",
    "company": "title",
    "title": "company",
    "birthday": "notes",
    "address": "notes",
    "notes": "address",
    "website": "notes",
    "nickname": "notes",
    "last": "first",
}
# Seeded people: none shares a name, phone, email or company with the catalog's pools.
DISTRACTORS = [
    ("Anna", "Berg", "anna.berg@example.net", "(555) 622-1904", "Berg Architects"),
    ("Ben", "Okoro", "ben.okoro@example.net", "(555) 348-2210", ""),
    ("Carla", "Mendes", "carla.mendes@example.net", "(555) 771-0452", "Mendes Bakery"),
    ("David", "Levy", "david.levy@example.net", "(555) 259-8130", "Levy & Park LLP"),
    ("Elena", "Petrova", "elena.p@example.net", "(555) 480-3317", ""),
    ("Felix", "Wagner", "felix.wagner@example.net", "(555) 935-6621", "Wagner Auto Repair"),
    ("Gina", "Russo", "gina.russo@example.net", "(555) 164-7709", ""),
    ("Hugo", "Laurent", "hugo.laurent@example.net", "(555) 817-2046", "Laurent Studio"),
    ("Iris", "Novak", "iris.novak@example.net", "(555) 302-9985", ""),
    ("Jonas", "Eriksen", "jonas.eriksen@example.net", "(555) 546-1173", "Nordic Freight"),
    ("Kara", "Singh", "kara.singh@example.net", "(555) 689-4402", ""),
    ("Leo", "Marino", "leo.marino@example.net", "(555) 213-5568", "Marino Dental"),
    ("Nadia", "Hassan", "nadia.hassan@example.net", "(555) 871-3390", ""),
    ("Oscar", "Lindqvist", "oscar.l@example.net", "(555) 427-6615", "Lindqvist Design"),
    ("Mom", "", "", "(555) 390-1122", ""),
]
