"""Safari / Microsoft Edge / Firefox: ``app`` (windows, tabs, navigation and the browser's
data: what the controls change), ``views`` (everything drawn: the browser window, pages,
history, bookmarks, Firefox's Library, the settings of each look, menus and dialogs),
``oracle`` (every template of ``tasks/templates/web_browser.yaml``), ``widgets`` (links,
tabs, radio buttons and lists only the browser uses) and ``data`` (each look's names and
defaults, the local copies of the sites, URL helpers, seeded content)."""

from cua_bench.envs.sim.apps.web_browser.app import WebBrowserApp
from cua_bench.envs.sim.apps.web_browser.oracle import WebBrowserOracle

__all__ = ["WebBrowserApp", "WebBrowserOracle"]
