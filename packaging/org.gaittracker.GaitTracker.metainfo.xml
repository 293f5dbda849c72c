<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<component type="desktop-application">
  <id>org.gaittracker.GaitTracker</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>GaitTracker</name>
  <summary>3D lower-limb tracking and gait analysis from four IMUs</summary>
  <description>
    <p>
      GaitTracker shows a patient's walk in 3D from four inertial sensors on the thighs and shanks,
      without a magnetometer, and computes the gait parameters a rehabilitation clinician reads:
      stride and step length, step width, cycle, swing and stance time, knee angle, symmetry and
      walking distance, each against its normal range with the range's source.
    </p>
    <p>
      It plays a recorded session back at any speed with one playhead for every view, and it
      connects to the kit over a serial or Bluetooth serial port to record and watch a walk live.
    </p>
  </description>
  <launchable type="desktop-id">org.gaittracker.GaitTracker.desktop</launchable>
  <url type="homepage">https://gaittracker.invalid</url>
  <developer_name>The GaitTracker developers</developer_name>
  <categories>
    <category>Science</category>
    <category>MedicalSoftware</category>
  </categories>
  <provides>
    <binary>gaittracker</binary>
    <mediatype>application/x-gaittracker-session</mediatype>
  </provides>
  <screenshots>
    <screenshot type="default">
      <caption>Playback of the demo walk: 3D skeleton, angles, gait phases and parameters</caption>
      <image>https://gaittracker.invalid/screenshots/playback.png</image>
    </screenshot>
  </screenshots>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-13"/>
  </releases>
</component>
