"""Data of the file manager: views, sort keys, columns, file kinds, the apps that open
each type, seeded distractor content, and small helpers on file names."""

from __future__ import annotations

from datetime import datetime
from functools import lru_cache
from typing import Any

USER = "alex"
NOW = datetime(2027, 1, 4, 9, 41)  # the clock in the top bar / taskbar
TRASH = "trash:"
LOOKS = ("macos", "windows", "linux")

VIEWS = {  # look -> [(state key, label)], in menu order
    "macos": [
        ("icons", "as Icons"),
        ("list", "as List"),
        ("columns", "as Columns"),
        ("gallery", "as Gallery"),
    ],
    "windows": [
        ("extra_large_icons", "Extra large icons"),
        ("large_icons", "Large icons"),
        ("medium_icons", "Medium icons"),
        ("small_icons", "Small icons"),
        ("list", "List"),
        ("details", "Details"),
        ("tiles", "Tiles"),
        ("content", "Content"),
    ],
    "linux": [("list", "List"), ("grid", "Grid")],
}
DEFAULT_VIEW = {"macos": "icons", "windows": "details", "linux": "grid"}
GRIDS = {  # (look, view) -> (cell width, cell height, style) of the grid-like views
    ("macos", "icons"): (104, 100, "icon"),
    ("windows", "extra_large_icons"): (196, 196, "icon"),
    ("windows", "large_icons"): (132, 128, "icon"),
    ("windows", "medium_icons"): (100, 90, "icon"),
    ("windows", "small_icons"): (210, 26, "small"),
    ("windows", "list"): (230, 26, "small"),
    ("windows", "tiles"): (260, 64, "tile"),
    ("linux", "grid"): (112, 104, "icon"),
}
SORTS = {  # look -> [(label, sort key, reversed)]
    "macos": [
        ("Name", "name", False),
        ("Kind", "kind", False),
        ("Date Modified", "date_modified", False),
        ("Size", "size", False),
    ],
    "windows": [
        ("Name", "name", False),
        ("Date modified", "date_modified", False),
        ("Type", "kind", False),
        ("Size", "size", False),
    ],
    "linux": [
        ("A-Z", "name", False),
        ("Z-A", "name", True),
        ("Last Modified", "date_modified", False),
        ("First Modified", "date_modified", True),
        ("Size", "size", False),
        ("Type", "kind", False),
    ],
}
COLUMNS = {  # look -> [(title, width, sort key)] of the list / details view
    "macos": [
        ("Name", 290, "name"),
        ("Date Modified", 200, "date_modified"),
        ("Size", 80, "size"),
        ("Kind", 170, "kind"),
    ],
    "windows": [
        ("Name", 270, "name"),
        ("Date modified", 160, "date_modified"),
        ("Type", 190, "kind"),
        ("Size", 90, "size"),
    ],
    "linux": [("Name", 320, "name"), ("Size", 100, "size"), ("Modified", 150, "date_modified")],
}
KINDS = {  # extension -> (Finder kind, File Explorer type, Files type, typical KB)
    "pdf": ("PDF document", "PDF File", "PDF document", 180),
    "docx": ("Microsoft Word document", "Microsoft Word Document", "Word document", 40),
    "xlsx": ("Microsoft Excel workbook", "Microsoft Excel Worksheet", "Excel spreadsheet", 30),
    "pptx": ("PowerPoint presentation", "Microsoft PowerPoint Presentation", "Presentation", 900),
    "txt": ("Plain Text", "Text Document", "Plain text document", 0),
    "md": ("Markdown document", "Markdown Source File", "Markdown document", 0),
    "csv": ("comma-separated values", "CSV File", "CSV document", 0),
    "html": ("HTML text", "HTML Document", "HTML document", 0),
    "jpg": ("JPEG image", "JPG File", "JPEG image", 2400),
    "png": ("PNG image", "PNG File", "PNG image", 800),
    "zip": ("ZIP archive", "Compressed (zipped) Folder", "Zip archive", 0),
    "7z": ("7-Zip archive", "7Z File", "7-zip archive", 5000),
    "gz": ("gzip compressed archive", "GZ File", "Tar archive (gzip-compressed)", 3000),
    "xz": ("xz compressed archive", "XZ File", "Tar archive (xz-compressed)", 3000),
    "mp3": ("MP3 audio", "MP3 File", "MP3 audio", 6000),
    "m4a": ("Apple MPEG-4 audio", "M4A File", "MPEG-4 audio", 4000),
    "wav": ("Waveform audio", "WAV File", "WAV audio", 20000),
    "mp4": ("MPEG-4 movie", "MP4 File", "MPEG-4 video", 90000),
    "mov": ("QuickTime movie", "MOV File", "QuickTime video", 120000),
    "m3u": ("M3U playlist", "M3U File", "MP3 audio (streamed)", 0),
}
FOLDER_KIND = {"macos": "Folder", "windows": "File folder", "linux": "Folder"}
OPENERS = {  # extension -> apps offered by Open With / Get Info / Properties
    "pdf": ["document_viewer", "chrome", "web_browser", "word_processor"],
    "txt": ["text_editor", "vscode", "word_processor"],
    "md": ["text_editor", "vscode", "web_browser"],
    "csv": ["spreadsheet", "text_editor", "vscode"],
    "html": ["web_browser", "chrome", "vscode", "text_editor"],
    "mp3": ["music", "video_player", "voice_recorder"],
    "docx": ["word_processor", "text_editor"],
    "xlsx": ["spreadsheet"],
    "jpg": ["photos", "document_viewer"],
    "png": ["photos", "document_viewer"],
}
DEFAULT_APPS = {
    "pdf": "document_viewer",
    "txt": "text_editor",
    "md": "text_editor",
    "csv": "spreadsheet",
    "html": "web_browser",
    "mp3": "music",
    "m4a": "music",
    "mp4": "video_player",
    "mov": "video_player",
    "jpg": "photos",
    "png": "photos",
    "docx": "word_processor",
    "xlsx": "spreadsheet",
    "pptx": "presentation",
    "zip": "archive_manager",
}
DEFAULT_FAVORITES = {
    "macos": ["~/Desktop", "~/Documents", "~/Downloads"],
    "windows": ["~/Desktop", "~/Downloads", "~/Documents", "~/Pictures", "~/Music", "~/Videos"],
    "linux": ["~/Documents", "~/Downloads", "~/Music", "~/Pictures", "~/Videos"],
}
COPY_NAME = {  # look -> how a pasted copy next to its original is named
    "macos": ("{stem} copy{ext}", "{stem} copy {n}{ext}"),
    "windows": ("{stem} - Copy{ext}", "{stem} - Copy ({n}){ext}"),
    "linux": ("{stem} (Copy){ext}", "{stem} (Copy {n}){ext}"),
}
NEW_FOLDER = {"macos": "untitled folder", "windows": "New folder", "linux": "Untitled Folder"}
HIDDEN_NAMES = {"desktop.ini", "NTUSER.DAT", "AppData", "Thumbs.db"}
ARCHIVE_FORMATS = [(".zip", "zip"), (".tar.xz", "tar.xz"), (".7z", "7z")]

# Seeded content: names outside every task pool, so no task starts done or collides.
DISTRACTOR_FOLDERS = {
    "~/Documents": ["Letters", "Family", "Work Notes", "Book Club"],
    "~/Pictures": ["Wallpapers", "Phone Backup"],
    "~/Music": ["Podcasts"],
}
DISTRACTOR_FILES = {
    "~/Documents": [
        "car-service-2025.pdf",
        "birthday-list.docx",
        "household-inventory.xlsx",
        "warranty-card.pdf",
        "Book Club Schedule.docx",
    ],
    "~/Downloads": [
        "concert-tickets.pdf",
        "wallpaper-forest.jpg",
        "statement-april.pdf",
        "font-pack.zip",
        "vacation-checklist.pdf",
    ],
    "~/Desktop": ["desk-photo.jpg", "moodboard.png", "Shortcuts.pdf"],
    "~/Pictures": ["IMG_1204.jpg", "IMG_1205.jpg", "family-reunion.jpg", "sunrise-harbor.jpg"],
    "~/Music": ["guitar-lesson.mp3", "choir-rehearsal.m4a", "morning-playlist.m3u"],
    "~/Videos": ["graduation.mp4", "timelapse-city.mov"],
    "~/Documents/Letters": ["letter-to-landlord.docx", "thank-you-note.docx"],
    "~/Documents/Family": ["family-tree.pdf"],
}
HIDDEN_FILES = {
    "macos": ["~/.zshrc", "~/.ssh/known_hosts", "~/Documents/.DS_Store", "~/Desktop/.DS_Store"],
    "windows": ["~/NTUSER.DAT", "~/AppData/Local/cache.db", "~/Documents/desktop.ini"],
    "linux": ["~/.bashrc", "~/.profile", "~/.config/user-dirs.dirs", "~/Documents/.notes.swp"],
}
HIDDEN_EVERYWHERE = {"macos": ".DS_Store", "windows": "desktop.ini", "linux": ".directory"}
DISTRACTOR_TRASH = [
    ("old-wallpaper.jpg", "~/Pictures"),
    ("Untitled 2.txt", "~/Desktop"),
    ("draft-invitation.docx", "~/Documents"),
    ("installer-log.txt", "~/Downloads"),
]
TAG_MARK = {"macos": None, "windows": "favorite", "linux": "starred"}


@lru_cache(maxsize=1)
def _app_rows() -> dict[str, Any]:
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks.catalog import load_apps

    return load_apps(default_catalog_dir())


def app_label(app_id: str, look: str) -> str:
    row = _app_rows().get(app_id)
    return getattr(row.names, look) if row is not None else app_id


def ext_of(name: str) -> str:
    stem, dot, ext = name.rpartition(".")
    return ext.lower() if dot and stem else ""


def split_name(name: str) -> tuple[str, str]:
    """('Resume', '.docx'); a compound 'tar.gz' stays one extension."""
    for compound in (".tar.gz", ".tar.xz"):
        if name.lower().endswith(compound) and len(name) > len(compound):
            return name[: -len(compound)], name[-len(compound) :]
    stem, dot, ext = name.rpartition(".")
    return (stem, dot + ext) if dot and stem else (name, "")


def is_hidden(name: str) -> bool:
    return name.startswith(".") or name in HIDDEN_NAMES


def within(path: str, folder: str) -> bool:
    return path == folder or path.startswith(folder.rstrip("/") + "/")
