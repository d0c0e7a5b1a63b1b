"""Data of the simulated browser: each look's names and defaults, the local copies of
the sites it serves (there is no internet), and URL helpers.

Pages are small on purpose: a title, a few lines and links. A URL the browser has no
copy of gets a generic page named after its domain, so any address an agent types
loads something.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from urllib.parse import SplitResult, parse_qs, quote_plus, urlsplit

from cua_bench.envs.sim import fs as paths


@dataclass(frozen=True)
class Look:
    """What differs between Safari, Edge and Firefox."""

    bar: str  # the folder shown as the bar under the toolbar
    folders: tuple[str, ...]  # built-in bookmark folders, bar first
    add_default: str  # where Command/Ctrl+D saves unless told otherwise
    newtab: str
    newtab_title: str
    private_newtab: str
    history_url: str
    bookmarks_url: str
    homepage: str
    engine: str
    engines: tuple[str, ...]
    zoom_steps: tuple[int, ...]
    app_title: str  # suffix of window titles
    private_label: str


LOOKS = {
    "macos": Look(
        bar="Favorites",
        folders=("Favorites", "Bookmarks Menu"),
        add_default="Bookmarks Menu",
        newtab="favorites://",
        newtab_title="Start Page",
        private_newtab="favorites://",
        history_url="history://",
        bookmarks_url="bookmarks://",
        homepage="https://www.apple.com/startpage/",
        engine="Google",
        engines=("Google", "Yahoo", "Bing", "DuckDuckGo", "Ecosia"),
        zoom_steps=(50, 75, 85, 100, 115, 125, 150, 175, 200, 250, 300),
        app_title="",
        private_label="Private",
    ),
    "windows": Look(
        bar="Favorites bar",
        folders=("Favorites bar", "Other favorites"),
        add_default="Other favorites",
        newtab="edge://newtab/",
        newtab_title="New tab",
        private_newtab="edge://newtab/",
        history_url="edge://history/all",
        bookmarks_url="edge://favorites/",
        homepage="https://www.msn.com/",
        engine="Bing",
        engines=("Bing", "Yahoo!", "Google", "DuckDuckGo", "Ecosia"),
        zoom_steps=(25, 33, 50, 67, 75, 80, 90, 100, 110, 125, 150, 175, 200, 250, 300, 400, 500),
        app_title=" - Microsoft Edge",
        private_label="InPrivate",
    ),
    "linux": Look(
        bar="Bookmarks Toolbar",
        folders=("Bookmarks Toolbar", "Bookmarks Menu", "Other Bookmarks"),
        add_default="Other Bookmarks",
        newtab="about:newtab",
        newtab_title="New Tab",
        private_newtab="about:privatebrowsing",
        history_url="about:history",
        bookmarks_url="about:bookmarks",
        homepage="about:home",
        engine="Google",
        engines=("Google", "Bing", "DuckDuckGo", "Amazon.com", "eBay", "Wikipedia (en)"),
        zoom_steps=(30, 50, 67, 80, 90, 100, 110, 120, 133, 150, 170, 200, 240, 300, 400, 500),
        app_title=" — Mozilla Firefox",
        private_label="Private browsing",
    ),
}

ENGINE_HOSTS = {
    "Google": "https://www.google.com",
    "Bing": "https://www.bing.com",
    "DuckDuckGo": "https://duckduckgo.com",
    "Yahoo": "https://search.yahoo.com",
    "Yahoo!": "https://search.yahoo.com",
    "Ecosia": "https://www.ecosia.org",
    "Amazon.com": "https://www.amazon.com",
    "eBay": "https://www.ebay.com",
    "Wikipedia (en)": "https://en.wikipedia.org",
}
INTERNAL_SCHEMES = ("favorites:", "history:", "bookmarks:", "edge:", "about:")
DOWNLOADABLE = (".pdf", ".zip", ".dmg", ".exe", ".epub", ".csv", ".tar.gz")
PRINTERS = ("HP LaserJet Pro M404", "Brother HL-L2350DW")


def folder_label(path: str, os: str) -> str:
    """How the look ``os`` shows a folder of the home: a Windows path, a Linux path, or
    (Safari) the folder's name."""
    rel = paths.norm(path)[2:]
    if os == "windows":
        return "C:\\Users\\alex\\" + rel.replace("/", "\\")
    if os == "linux":
        return "/home/alex/" + rel
    return paths.name(path)


# ---------------------------------------------------------------- URLs


def split(url: str) -> SplitResult:
    """``urlsplit`` that never raises: whatever an agent types must load something."""
    try:
        parts = urlsplit(url)
        parts.hostname  # noqa: B018 (a bad '[...]' host raises only here)
        return parts
    except ValueError:
        return urlsplit("")


def is_internal(url: str) -> bool:
    return not url or url.startswith(INTERNAL_SCHEMES)


def host(url: str) -> str:
    """'www.nasa.gov' for 'https://www.nasa.gov/news'; '' for internal pages."""
    if is_internal(url):
        return ""
    return (split(url).hostname or "").lower()


def site(url: str) -> str:
    """The host without 'www.', as the browsers list sites ('nasa.gov')."""
    h = host(url)
    return h[4:] if h.startswith("www.") else h


def file_name(url: str) -> str:
    return split(url).path.rstrip("/").rsplit("/", 1)[-1] or "download"


def is_download(url: str) -> bool:
    return not is_internal(url) and split(url).path.lower().endswith(DOWNLOADABLE)


def search_url(engine: str, words: str) -> str:
    """'<engine>/search?q=<words joined by +>' (the catalog's contract)."""
    base = ENGINE_HOSTS.get(engine, ENGINE_HOSTS["Google"])
    return f"{base}/search?q={quote_plus(words.strip())}"


def search_query(url: str) -> str | None:
    parts = split(url)
    if is_internal(url) or parts.path != "/search":
        return None
    q = parse_qs(parts.query).get("q")
    return q[0] if q else None


def resolve(text: str, engine: str) -> str | None:
    """What the address bar loads for ``text``: the URL itself or a search."""
    t = text.strip()
    if not t:
        return None
    if t.startswith("about:settings"):  # Firefox's other name for its settings page
        t = "about:preferences" + t[len("about:settings") :]
    if "://" in t.split(" ")[0] or t.startswith(("about:", "edge:")):
        return t
    if " " not in t and ("." in t or t.startswith("localhost")):
        return "https://" + t
    return search_url(engine, t)


# ---------------------------------------------------------------- pages


@dataclass(frozen=True)
class Page:
    title: str
    lines: tuple[str, ...] = ()
    links: tuple[tuple[str, str], ...] = ()  # (text, url)
    kind: str = "web"  # 'web', 'pdf', 'search'


@dataclass(frozen=True)
class SitePage:
    title: str
    lines: tuple[str, ...]
    links: tuple[tuple[str, str], ...] = field(default_factory=tuple)


def _p(title: str, lines: list[str], links: list[tuple[str, str]] | None = None) -> SitePage:
    return SitePage(title, tuple(lines), tuple(links or ()))


DL = "https://downloads.example.com/files/"
FILES = (
    "invoice-1042.pdf",
    "user-manual.pdf",
    "conference-program.pdf",
    "menu.pdf",
    "fonts.zip",
    "project-files.zip",
    "sample-data.csv",
    "brochure.pdf",
)

# Home pages by site (host without www.), then specific pages by URL.
SITES: dict[str, SitePage] = {
    "wikipedia.org": _p(
        "Wikipedia",
        ["The Free Encyclopedia", "Wikipedia is written collaboratively by volunteers."],
        [
            ("English — 6 800 000+ articles", "https://en.wikipedia.org/wiki/Main_Page"),
            ("Español", "https://es.wikipedia.org/"),
            ("Deutsch", "https://de.wikipedia.org/"),
        ],
    ),
    "en.wikipedia.org": _p(
        "Wikipedia, the free encyclopedia",
        ["Welcome to Wikipedia, the free encyclopedia that anyone can edit."],
        [
            ("Printing press", "https://en.wikipedia.org/wiki/Printing_press"),
            ("Denver", "https://en.wikipedia.org/wiki/Denver"),
        ],
    ),
    "bbc.com": _p(
        "BBC News - Home",
        ["Breaking news, analysis and video from around the world."],
        [
            ("World", "https://www.bbc.com/news/world"),
            ("Science", "https://www.bbc.com/news/science_and_environment"),
            ("Weather", "https://www.bbc.com/weather"),
        ],
    ),
    "github.com": _p(
        "GitHub: Let's build from here",
        ["The world's leading AI-powered developer platform."],
        [
            ("Trending", "https://github.com/trending"),
            ("python/cpython", "https://github.com/python/cpython"),
        ],
    ),
    "docs.python.org": _p(
        "3.13 Documentation",
        ["Welcome! This is the official documentation for Python 3.13."],
        [
            ("Tutorial", "https://docs.python.org/3/tutorial/"),
            ("Library Reference", "https://docs.python.org/3/library/"),
            (
                "Download these documents (zip)",
                "https://docs.python.org/3/archives/python-docs.zip",
            ),
        ],
    ),
    "news.ycombinator.com": _p(
        "Hacker News",
        ["1. Show HN: A tiny desktop simulator (example.com)", "2. The history of Unicode"],
        [
            ("new", "https://news.ycombinator.com/newest"),
            ("ask", "https://news.ycombinator.com/ask"),
        ],
    ),
    "nasa.gov": _p(
        "NASA",
        ["Explore the universe and discover our home planet."],
        [
            ("Image of the Day", "https://www.nasa.gov/image-of-the-day/"),
            ("Missions", "https://www.nasa.gov/missions/"),
        ],
    ),
    "openstreetmap.org": _p(
        "OpenStreetMap",
        ["OpenStreetMap is a map of the world, created by people like you."],
        [
            ("Export", "https://www.openstreetmap.org/export"),
            ("Help", "https://help.openstreetmap.org/"),
        ],
    ),
    "developer.mozilla.org": _p(
        "MDN Web Docs",
        ["Resources for developers, by developers."],
        [
            ("CSS reference", "https://developer.mozilla.org/en-US/docs/Web/CSS/Reference"),
            ("JavaScript", "https://developer.mozilla.org/en-US/docs/Web/JavaScript"),
        ],
    ),
    "stackoverflow.com": _p(
        "Stack Overflow - Where Developers Learn, Share, & Build Careers",
        ["Every developer has a tab open to Stack Overflow."],
        [
            ("Questions", "https://stackoverflow.com/questions"),
            ("Tags", "https://stackoverflow.com/tags"),
        ],
    ),
    "archive.org": _p(
        "Internet Archive: Digital Library of Free & Borrowable Texts, Movies, Music",
        ["Internet Archive is a non-profit library of millions of free texts and more."],
        [
            ("Wayback Machine", "https://web.archive.org/"),
            ("Books", "https://archive.org/details/texts"),
        ],
    ),
    "web.archive.org": _p(
        "Wayback Machine",
        ["Explore more than 900 billion web pages saved over time."],
        [("Internet Archive", "https://archive.org")],
    ),
    "gutenberg.org": _p(
        "Free eBooks | Project Gutenberg",
        ["Project Gutenberg is a library of over 70,000 free eBooks."],
        [
            ("Top 100 EBooks", "https://www.gutenberg.org/browse/scores/top"),
            ("Pride and Prejudice (EPUB)", "https://www.gutenberg.org/ebooks/1342.epub"),
        ],
    ),
    "weather.gov": _p(
        "National Weather Service",
        ["Hazardous weather outlooks, forecasts and radar for the United States."],
        [("Forecast for Denver", "https://forecast.weather.gov/MapClick.php?CityName=Denver")],
    ),
    "forecast.weather.gov": _p(
        "Forecast for Denver", ["Tonight: Mostly clear, with a low around 28."], []
    ),
    "apple.com": _p(
        "Apple",
        ["Discover the innovative world of Apple."],
        [("Mac", "https://www.apple.com/mac/"), ("Support", "https://support.apple.com/")],
    ),
    "msn.com": _p(
        "MSN",
        ["Your customizable and curated collection of the best in news, weather and more."],
        [
            ("Weather", "https://www.msn.com/en-us/weather"),
            ("Money", "https://www.msn.com/en-us/money"),
        ],
    ),
    "downloads.example.com": _p(
        "Example Downloads",
        ["Sample files for testing downloads."],
        [("Browse all files", DL)],
    ),
}
PAGES: dict[str, SitePage] = {
    "https://www.nasa.gov/image-of-the-day": _p(
        "NASA Image of the Day", ["A new picture of our universe every day."]
    ),
    "https://docs.python.org/3/tutorial": _p(
        "The Python Tutorial",
        ["Python is an easy to learn, powerful programming language."],
        [("1. Whetting Your Appetite", "https://docs.python.org/3/tutorial/appetite.html")],
    ),
    "https://developer.mozilla.org/en-US/docs/Web/CSS/Reference": _p(
        "CSS Reference", ["Use this CSS reference to browse an alphabetical index of properties."]
    ),
    "https://www.bbc.com/weather": _p(
        "BBC Weather", ["Find a forecast: enter a town or postcode."]
    ),
    "https://www.bbc.com/news": SITES["bbc.com"],
    "https://docs.python.org/3": SITES["docs.python.org"],
    "https://www.gutenberg.org/browse/scores/top": _p(
        "Top 100 EBooks", ["Top 100 EBooks yesterday, last 7 days and last 30 days."]
    ),
    "https://github.com/trending": _p(
        "GitHub Trending", ["See what the GitHub community is excited about today."]
    ),
    "https://forecast.weather.gov/MapClick.php?CityName=Denver": SITES["forecast.weather.gov"],
    DL.rstrip("/"): _p(
        "Index of /files/",
        ["Click a file to download it."],
        [(name, DL + name) for name in FILES],
    ),
}


def internal_title(url: str, look: Look) -> str:
    """Tab titles of the browser's own pages."""
    if url in (look.newtab, look.private_newtab, "about:home", "about:blank", ""):
        return "Private Browsing" if url == "about:privatebrowsing" else look.newtab_title
    for prefix, title in (
        ("edge://settings", "Settings"),
        ("about:preferences", "Settings"),
        ("edge://favorites", "Favorites"),
        ("bookmarks:", "Bookmarks"),
        ("history:", "History"),
        ("edge://history", "History"),
        ("edge://downloads", "Downloads"),
        ("about:downloads", "Downloads"),
    ):
        if url.startswith(prefix):
            return title
    return url


def page_for(url: str, look: Look) -> Page:
    """The local page the browser shows for ``url``."""
    if is_internal(url):
        return Page(internal_title(url, look))
    q = search_query(url)
    if q is not None:
        engine = next(
            (e for e, h in ENGINE_HOSTS.items() if h == url.split("/search")[0]), "Google"
        )
        words = q.replace("+", " ")
        return Page(
            f"{words} - {engine} Search",
            (f"About 1,240,000 results for “{words}”",),
            (
                (
                    f"{words.capitalize()} - Wikipedia",
                    "https://en.wikipedia.org/wiki/" + quote_plus(words),
                ),
                (
                    f"{words.capitalize()}: a complete guide",
                    f"https://www.example.com/guides/{quote_plus(words)}",
                ),
                (
                    f"Questions about {words}",
                    "https://stackoverflow.com/search?tab=" + quote_plus(words),
                ),
            ),
            kind="search",
        )
    if url.lower().endswith(".pdf"):
        return Page(file_name(url), ("PDF document", url), kind="pdf")
    key = url.rstrip("/")
    if key in PAGES:
        sp = PAGES[key]
        return Page(sp.title, sp.lines, sp.links)
    s = site(url)
    if s in SITES and split(url).path.strip("/") == "":
        sp = SITES[s]
        return Page(sp.title, sp.lines, sp.links)
    if s:
        path = split(url).path.strip("/").replace("-", " ").replace("_", " ")
        title = path.rsplit("/", 1)[-1].capitalize() + " - " + s if path else s
        return Page(
            title,
            (
                f"This is the local copy of {s}.",
                "No internet here: the browser serves saved pages.",
            ),
            ((f"{s} home", f"https://{host(url)}/"),),
        )
    return Page(url)


# ---------------------------------------------------------------- seeded content

# Sites the seed uses for distractor bookmarks, history, cookies: none of them is in the
# catalog's 'websites' pool, so no seeded item can make a task start done.
DISTRACTORS = (
    ("The New York Times", "https://www.nytimes.com/"),
    ("YouTube", "https://www.youtube.com/"),
    ("Reddit - Dive into anything", "https://www.reddit.com/"),
    ("Amazon.com", "https://www.amazon.com/"),
    ("IMDb: Ratings, Reviews, and Where to Watch", "https://www.imdb.com/"),
    ("ESPN", "https://www.espn.com/"),
    ("Allrecipes", "https://www.allrecipes.com/"),
    ("The Guardian", "https://www.theguardian.com/international"),
    ("Khan Academy", "https://www.khanacademy.org/"),
    ("Etsy", "https://www.etsy.com/"),
)
# History visits to pages of pool sites: "delete every site.domain page" must find them.
POOL_VISITS = (
    ("Printing press - Wikipedia", "https://en.wikipedia.org/wiki/Printing_press"),
    ("python/cpython", "https://github.com/python/cpython"),
    ("Newest 'python' Questions", "https://stackoverflow.com/questions/tagged/python"),
    ("Science & Environment - BBC News", "https://www.bbc.com/news/science_and_environment"),
    ("Missions - NASA", "https://www.nasa.gov/missions/"),
)
for _title, _url in DISTRACTORS:
    SITES.setdefault(
        site(_url), _p(_title, [f"Welcome to {_title}."], [("Sign in", _url + "login")])
    )
PAGES["https://www.apple.com/startpage"] = _p(
    "Apple Start Page",
    ["Your favorites and frequently visited sites."],
    [("Apple", "https://www.apple.com/")],
)

SEED_FOLDERS = ("Shopping", "Podcasts", "Finance")
SEED_DOWNLOADS = ("statement-2024.pdf", "photo-archive.zip", "tax-form.pdf")
