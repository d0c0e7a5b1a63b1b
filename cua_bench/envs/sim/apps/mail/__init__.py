"""Mail / Outlook / Thunderbird: ``app`` (the mailbox, and what the viewer, folders and
settings do), ``compose`` (the compose windows: replies, forwards, drafts, Send),
``views`` (viewer, compose window, menus, dialog forms), ``widgets`` (the reading pane's
text, the message list's keys), ``oracle`` (every template of
``tasks/templates/mail.yaml``), ``data`` (each look's words, the seeded mail, addresses)."""

from cua_bench.envs.sim.apps.mail.app import MailApp
from cua_bench.envs.sim.apps.mail.data import DISTRACTOR_FOLDERS, DISTRACTOR_MESSAGES
from cua_bench.envs.sim.apps.mail.oracle import MailOracle

__all__ = ["DISTRACTOR_FOLDERS", "DISTRACTOR_MESSAGES", "MailApp", "MailOracle"]
