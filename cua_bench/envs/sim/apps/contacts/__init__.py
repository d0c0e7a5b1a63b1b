"""Contacts / People / GNOME Contacts: ``app`` (the cards, the main window's selection and
Edit mode, what the UI does to them), ``views`` (main window, card, Edit form, settings,
menus), ``widgets`` (the contact list), ``oracle`` (every template of
``tasks/templates/contacts.yaml``), ``fields`` (typed dates, addresses, search), ``data``
(field names per look, seeded people)."""

from cua_bench.envs.sim.apps.contacts.app import ContactsApp
from cua_bench.envs.sim.apps.contacts.fields import parse_date
from cua_bench.envs.sim.apps.contacts.oracle import ContactsOracle

__all__ = ["ContactsApp", "ContactsOracle", "parse_date"]
