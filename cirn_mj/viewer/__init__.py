"""The browser viewer for episodes (viser), live agents and episode videos."""
