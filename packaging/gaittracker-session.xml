<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The session file (docs/session-files.md): an SQLite database with the extension .gts. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-gaittracker-session">
    <comment>GaitTracker session</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <generic-icon name="org.gaittracker.GaitTracker"/>
    <glob pattern="*.gts" weight="60"/>
  </mime-type>
</mime-info>
