"""System Settings content and tables: the panes per OS and the sub-pages they link to,
the value tables (time zones, regions, languages, accents, screen-off delays), the
seeded distractor content and the system state's defaults."""

from __future__ import annotations

import copy
from typing import Any

# ---------------------------------------------------------------- navigation tables

# Sidebar panes per look: (key, label). Keys are stable widget-id parts.
SIDEBAR: dict[str, list[tuple[str, str]]] = {
    "macos": [
        ("wifi", "Wi-Fi"),
        ("bluetooth", "Bluetooth"),
        ("network", "Network"),
        ("notifications", "Notifications"),
        ("sound", "Sound"),
        ("focus", "Focus"),
        ("screen_time", "Screen Time"),
        ("general", "General"),
        ("appearance", "Appearance"),
        ("accessibility", "Accessibility"),
        ("control_center", "Control Center"),
        ("siri", "Siri & Spotlight"),
        ("privacy", "Privacy & Security"),
        ("desktop_dock", "Desktop & Dock"),
        ("displays", "Displays"),
        ("wallpaper", "Wallpaper"),
        ("screen_saver", "Screen Saver"),
        ("battery", "Battery"),
        ("lock_screen", "Lock Screen"),
        ("touch_id", "Touch ID & Password"),
        ("users", "Users & Groups"),
        ("keyboard", "Keyboard"),
        ("mouse", "Mouse"),
        ("trackpad", "Trackpad"),
        ("printers", "Printers & Scanners"),
    ],
    "windows": [
        ("system", "System"),
        ("bluetooth_devices", "Bluetooth & devices"),
        ("network", "Network & internet"),
        ("personalization", "Personalization"),
        ("apps", "Apps"),
        ("accounts", "Accounts"),
        ("time_language", "Time & language"),
        ("gaming", "Gaming"),
        ("accessibility", "Accessibility"),
        ("privacy", "Privacy & security"),
        ("windows_update", "Windows Update"),
    ],
    "linux": [
        ("wifi", "Wi-Fi"),
        ("network", "Network"),
        ("bluetooth", "Bluetooth"),
        ("displays", "Displays"),
        ("sound", "Sound"),
        ("power", "Power"),
        ("multitasking", "Multitasking"),
        ("appearance", "Appearance"),
        ("apps", "Apps"),
        ("notifications", "Notifications"),
        ("search", "Search"),
        ("online_accounts", "Online Accounts"),
        ("sharing", "Sharing"),
        ("mouse_touchpad", "Mouse & Touchpad"),
        ("keyboard", "Keyboard"),
        ("color", "Color"),
        ("printers", "Printers"),
        ("accessibility", "Accessibility"),
        ("privacy", "Privacy & Security"),
        ("system", "System"),
    ],
}

# Sub-pages a page links to, per look: (look, page key) -> [(key, label)].
CHILDREN: dict[tuple[str, str], list[tuple[str, str]]] = {
    ("macos", "general"): [
        ("about", "About"),
        ("software_update", "Software Update"),
        ("storage", "Storage"),
        ("airdrop", "AirDrop & Handoff"),
        ("login_items", "Login Items & Extensions"),
        ("language_region", "Language & Region"),
        ("datetime", "Date & Time"),
        ("sharing", "Sharing"),
        ("time_machine", "Time Machine"),
        ("transfer_reset", "Transfer or Reset"),
    ],
    ("macos", "privacy"): [
        ("location", "Location Services"),
        ("contacts", "Contacts"),
        ("calendars", "Calendars"),
        ("photos", "Photos"),
        ("microphone", "Microphone"),
        ("camera", "Camera"),
        ("full_disk", "Full Disk Access"),
        ("analytics", "Analytics & Improvements"),
    ],
    ("windows", "system"): [
        ("display", "Display"),
        ("sound", "Sound"),
        ("notifications", "Notifications"),
        ("focus", "Focus"),
        ("power", "Power & battery"),
        ("storage", "Storage"),
        ("nearby", "Nearby sharing"),
        ("multitasking", "Multitasking"),
        ("about", "About"),
    ],
    ("windows", "bluetooth_devices"): [
        ("devices", "Devices"),
        ("printers", "Printers & scanners"),
        ("mouse", "Mouse"),
        ("touchpad", "Touchpad"),
        ("autoplay", "AutoPlay"),
    ],
    ("windows", "network"): [
        ("wifi", "Wi-Fi"),
        ("ethernet", "Ethernet"),
        ("vpn", "VPN"),
        ("proxy", "Proxy"),
    ],
    ("windows", "personalization"): [
        ("background", "Background"),
        ("colors", "Colors"),
        ("themes", "Themes"),
        ("lock_screen", "Lock screen"),
        ("start", "Start"),
        ("taskbar", "Taskbar"),
    ],
    ("windows", "accounts"): [
        ("your_info", "Your info"),
        ("email_accounts", "Email & accounts"),
        ("sign_in", "Sign-in options"),
        ("family", "Family"),
        ("other_users", "Other users"),
    ],
    ("windows", "time_language"): [
        ("datetime", "Date & time"),
        ("language_region", "Language & region"),
        ("typing", "Typing"),
        ("speech", "Speech"),
    ],
    ("windows", "privacy"): [
        ("find_device", "Find my device"),
        ("encryption", "Device encryption"),
        ("developers", "For developers"),
        ("location", "Location"),
        ("camera", "Camera"),
        ("microphone", "Microphone"),
        ("notifications_access", "Notifications"),
    ],
    ("linux", "privacy"): [
        ("screen_lock", "Screen Lock"),
        ("location", "Location"),
        ("file_history", "File History & Trash"),
        ("diagnostics", "Diagnostics"),
        ("device_security", "Device Security"),
    ],
    ("linux", "system"): [
        ("region_language", "Region & Language"),
        ("datetime", "Date & Time"),
        ("users", "Users"),
        ("remote_desktop", "Remote Desktop"),
        ("ssh", "Secure Shell"),
        ("about", "About"),
        ("software_updates", "Software Updates"),
    ],
}

# Labels of sub-pages reached by rows that are not in CHILDREN.
EXTRA_LABELS = {
    "night_light": {"windows": "Night light", "linux": "Night Light"},
    "volume_mixer": {"windows": "Volume mixer"},
    "available": {"windows": "Show available networks"},
    "lang_options": {"windows": "Language options"},
    "formats": {"windows": "Regional format"},
}

# Filler pages: a few controls of no task, so every pane has something in it.
FILLER: dict[str, list[str]] = {
    "network": ["Firewall", "Limit IP address tracking"],
    "screen_time": ["Share across devices", "Lock Screen Time settings"],
    "accessibility": ["Reduce motion", "Increase contrast", "Sticky Keys"],
    "siri": ["Ask Siri", "Show Spotlight suggestions"],
    "desktop_dock": ["Automatically hide and show the Dock", "Show suggested and recent apps"],
    "screen_saver": ["Show with clock"],
    "battery": ["Low Power Mode", "Optimize video streaming while on battery"],
    "touch_id": ["Use Touch ID to unlock your Mac", "Use Touch ID for Apple Pay"],
    "printers": ["Share printers on this network"],
    "apps": ["Share across devices", "Archive apps"],
    "gaming": ["Game Mode", "Record what happened"],
    "windows_update": ["Get the latest updates as soon as they're available"],
    "multitasking": ["Hot Corner", "Active Screen Edges"],
    "search": ["App Search"],
    "online_accounts": ["Show Online Accounts in Files"],
    "sharing": ["File Sharing", "Media Sharing"],
    "color": ["Color Calibration"],
    "storage": ["Storage Sense"],
    "nearby": ["Nearby sharing"],
    "focus": ["Show the timer in the taskbar", "Turn on do not disturb"],
    "about": [],
    "devices": ["Show notifications to connect using Swift Pair"],
    "autoplay": ["Use AutoPlay for all media and devices"],
    "ethernet": ["Metered connection"],
    "vpn": ["Allow VPN over metered networks"],
    "proxy": ["Automatically detect settings"],
    "themes": [],
    "lock_screen": ["Show the lock screen background picture on the sign-in screen"],
    "start": ["Show recently added apps", "Show recommendations"],
    "taskbar": ["Automatically hide the taskbar"],
    "your_info": [],
    "email_accounts": [],
    "sign_in": ["Use Windows Hello"],
    "family": [],
    "typing": ["Autocorrect misspelled words", "Highlight misspelled words"],
    "speech": ["Recognize non-native accents"],
    "find_device": ["Find my device"],
    "encryption": ["Device encryption"],
    "developers": ["Developer Mode"],
    "camera": ["Camera access"],
    "microphone": ["Microphone access"],
    "notifications_access": ["Notification access"],
    "contacts": [],
    "calendars": [],
    "photos": [],
    "full_disk": [],
    "analytics": ["Share Mac Analytics", "Share with app developers"],
    "software_update": ["Automatic updates"],
    "airdrop": ["Allow Handoff between this Mac and your iCloud devices"],
    "login_items": [],
    "time_machine": [],
    "transfer_reset": [],
    "screen_lock": ["Automatic Screen Lock", "Lock Screen Notifications"],
    "file_history": ["File History", "Automatically Delete Trash Content"],
    "diagnostics": ["Send Problem Reports"],
    "device_security": [],
    "remote_desktop": ["Desktop Sharing"],
    "ssh": ["Secure Shell"],
    "software_updates": ["Automatic Updates"],
}

DEFAULT_PAGE = {"macos": "appearance", "windows": "system", "linux": "wifi"}

# ---------------------------------------------------------------- value tables

BASE_LAYOUT = {"macos": "U.S.", "windows": "US", "linux": "English (US)"}
LAYOUTS = [
    "German",
    "French",
    "Spanish",
    "Italian",
    "Swedish",
    "Greek",
    "Dutch",
    "Portuguese",
    "Polish",
    "Norwegian",
]
UK_LAYOUT = {"macos": "British", "windows": "United Kingdom", "linux": "English (UK)"}

# zone -> (city, country, Windows label), in Windows' order (by UTC offset)
ZONES = {
    "Pacific/Honolulu": ("Honolulu", "U.S.A.", "(UTC-10:00) Hawaii"),
    "America/Los_Angeles": ("Los Angeles", "U.S.A.", "(UTC-08:00) Pacific Time (US & Canada)"),
    "America/Denver": ("Denver", "U.S.A.", "(UTC-07:00) Mountain Time (US & Canada)"),
    "America/Chicago": ("Chicago", "U.S.A.", "(UTC-06:00) Central Time (US & Canada)"),
    "America/Mexico_City": (
        "Mexico City",
        "Mexico",
        "(UTC-06:00) Guadalajara, Mexico City, Monterrey",
    ),
    "America/New_York": ("New York", "U.S.A.", "(UTC-05:00) Eastern Time (US & Canada)"),
    "America/Sao_Paulo": ("São Paulo", "Brazil", "(UTC-03:00) Brasilia"),
    "Europe/London": ("London", "U.K.", "(UTC+00:00) Dublin, Edinburgh, Lisbon, London"),
    "Europe/Berlin": (
        "Berlin",
        "Germany",
        "(UTC+01:00) Amsterdam, Berlin, Bern, Rome, Stockholm, Vienna",
    ),
    "Europe/Paris": ("Paris", "France", "(UTC+01:00) Brussels, Copenhagen, Madrid, Paris"),
    "Asia/Dubai": ("Dubai", "U.A.E.", "(UTC+04:00) Abu Dhabi, Muscat"),
    "Asia/Kolkata": ("Mumbai", "India", "(UTC+05:30) Chennai, Kolkata, Mumbai, New Delhi"),
    "Asia/Singapore": ("Singapore", "Singapore", "(UTC+08:00) Kuala Lumpur, Singapore"),
    "Asia/Tokyo": ("Tokyo", "Japan", "(UTC+09:00) Osaka, Sapporo, Tokyo"),
    "Australia/Sydney": ("Sydney", "Australia", "(UTC+10:00) Canberra, Melbourne, Sydney"),
}

# formats region (country) -> Windows "Regional format" label
REGIONS = {
    "United States": "English (United States)",
    "United Kingdom": "English (United Kingdom)",
    "Canada": "English (Canada)",
    "Australia": "English (Australia)",
    "India": "English (India)",
    "Germany": "German (Germany)",
    "France": "French (France)",
    "Spain": "Spanish (Spain)",
    "Mexico": "Spanish (Mexico)",
    "Italy": "Italian (Italy)",
    "Japan": "Japanese (Japan)",
    "Brazil": "Portuguese (Brazil)",
}

# display language -> (macOS label, Windows / GNOME label)
LANGUAGES = {
    "English": ("English (US)", "English (United States)"),
    "English (United Kingdom)": ("English (UK)", "English (United Kingdom)"),
    "English (Canada)": ("English (Canada)", "English (Canada)"),
    "English (Australia)": ("English (Australia)", "English (Australia)"),
    "German": ("Deutsch", "Deutsch (Deutschland)"),
    "French": ("Français", "Français (France)"),
    "Spanish": ("Español", "Español (España)"),
    "Italian": ("Italiano", "Italiano (Italia)"),
    "Japanese": ("Japanese", "Japanese (Japan)"),
    "Portuguese": ("Português", "Português (Brasil)"),
}
# the language a person might pick by mistake for a formats region
REGION_LANGUAGE = {
    "United Kingdom": "English (United Kingdom)",
    "Germany": "German",
    "Canada": "English (Canada)",
    "Australia": "English (Australia)",
    "France": "French",
    "Japan": "Japanese",
    "Spain": "Spanish",
    "Italy": "Italian",
}

# accent colour -> (macOS, Windows, GNOME name, RGB); None where the OS lacks it
ACCENTS = {
    "multicolor": ("Multicolor", None, None, (0, 122, 255)),
    "blue": ("Blue", "Blue", "Blue", (0, 122, 255)),
    "purple": ("Purple", "Purple", "Purple", (149, 61, 200)),
    "pink": ("Pink", "Pink", "Pink", (232, 72, 152)),
    "red": ("Red", "Red", "Red", (224, 42, 48)),
    "orange": ("Orange", "Orange", "Orange", (240, 130, 20)),
    "yellow": ("Yellow", "Yellow", "Yellow", (240, 190, 0)),
    "green": ("Green", "Green", "Green", (60, 170, 70)),
    "gray": ("Graphite", "Gray", "Slate", (130, 130, 136)),
}

# minutes -> label, per look (0 is Never)
SCREEN_OFF = {
    "macos": [(0, "Never")]
    + [(n, f"For {n} minute{'s' if n > 1 else ''}") for n in (1, 2, 3, 5, 10, 20, 30)]
    + [(60, "For 1 hour"), (120, "For 2 hours"), (180, "For 3 hours")],
    "windows": [(n, f"{n} minute{'s' if n > 1 else ''}") for n in (1, 2, 3, 5, 10, 15, 20, 30, 45)]
    + [(60, "1 hour"), (120, "2 hours"), (180, "3 hours"), (0, "Never")],
    "linux": [(n, f"{n} minute{'s' if n > 1 else ''}") for n in (1, 2, 3, 4, 5, 8, 10, 12, 15)]
    + [(0, "Never")],
}
NATURAL_WIN = {True: "Down motion scrolls up", False: "Down motion scrolls down"}
SHORT_TIMES = {"9:41 AM": False, "09:41 AM": False, "9:41": True, "09:41": True}
LONG_TIMES = ["9:41:07 AM", "09:41:07 AM", "9:41:07", "09:41:07"]
APP_MODES = ["Light", "Dark"]
FOCUSES = ("Do Not Disturb", "Sleep", "Personal", "Work", "Reduce Interruptions")

# Distractor content the seed draws from (names outside every task pool).
SEED_NETWORKS = ["NETGEAR-47", "xfinitywifi", "TP-Link_3C2A", "Neighbor-2.4G", "DIRECT-roku-551"]
SEED_DEVICES = [
    {"name": "Keychron K2", "paired": True, "connected": True},
    {"name": "Beats Studio Buds", "paired": True, "connected": False},
    {"name": "Xbox Wireless Controller", "paired": True, "connected": False},
    {"name": "UE Boom 3", "paired": False, "connected": False},
    {"name": "Pixel Watch", "paired": False, "connected": False},
]
SEED_NOTIFY_APPS = ["Mail", "Calendar", "Messages", "Photos", "Reminders", "Google Chrome"]
SEED_USERS = [
    {"full_name": "Jordan Lee", "username": "jordan", "account_type": "standard"},
    {"full_name": "Casey Park", "username": "casey", "account_type": "standard"},
]
SEED_PICTURES = ["IMG_1180.jpg", "vacation-rome.jpg", "screenshot-2027-01-04.png", "garden.jpg"]
PICTURE_EXTENSIONS = (".jpg", ".jpeg", ".png", ".heic")


def defaults(look: str) -> dict[str, Any]:
    """The system state before seeding: the documented paths and their starting values."""
    return {
        "appearance": {
            "theme": "light",
            "accent_color": "multicolor" if look == "macos" else "blue",
        },
        "display": {
            "night_light": False,
            "night_light_schedule": "off",
            "night_light_from": "22:00",
            "night_light_to": "07:00",
        },
        "desktop": {"wallpaper": "default"},
        "wifi": {"enabled": True, "network": None, "available_networks": []},
        "bluetooth": {"enabled": True, "devices": []},
        "sound": {"output_volume": 50, "output_muted": False, "alert_volume": 75},
        "notifications": {"do_not_disturb": False, "apps": []},
        "power": {"screen_off_minutes": 10},
        "keyboard": {"input_sources": [BASE_LAYOUT[look]]},
        "touchpad": {"natural_scrolling": look == "macos"},
        "mouse": {"natural_scrolling": look == "macos"},
        "datetime": {
            "auto_timezone": True,
            "timezone": "America/Chicago",
            "format_24h": look == "linux",
        },
        "language": {"region": "United States", "preferred": "English"},
        "users": [
            {"full_name": "Alex Morgan", "username": "alex", "account_type": "administrator"}
        ],
        "privacy": {"location_services": True},
    }


def merge_defaults(target: dict[str, Any], values: dict[str, Any]) -> None:
    """Fill in missing keys only: other apps (audio_settings) share these subtrees."""
    for key, value in values.items():
        if key not in target:
            target[key] = copy.deepcopy(value)
        elif isinstance(value, dict) and isinstance(target[key], dict):
            merge_defaults(target[key], value)


def slug(text: str) -> str:
    return "".join(c.lower() if c.isalnum() else "_" for c in text).strip("_")


def hhmm(hour: int, minute: int) -> str:
    return f"{hour:02d}:{minute:02d}"
