"""What the Clock draws, acting through the protocols of ``commands``: ``pages`` (the
window's tabs or navigation list, its pages of cards, the menus) and ``forms`` (the
dialog frame and the alarm, timer and world clock forms)."""
