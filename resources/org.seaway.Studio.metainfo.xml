<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.seaway.Studio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>Seaway Studio</name>
  <summary>Ship motion control design studio</summary>
  <summary xml:lang="de">Entwurfsstudio für Schiffsbewegungsregelungen</summary>
  <description>
    <p>
      Seaway simulates a ship's motions in waves in the time domain (six degrees of freedom,
      hydrostatic and Froude-Krylov forces on the instantaneous wetted hull) with fins,
      rudders, bilge keels, anti-roll tanks and moving masses, and shows how much a
      stabiliser reduces the roll.
    </p>
    <p xml:lang="de">
      Seaway simuliert die Bewegungen eines Schiffes im Seegang im Zeitbereich und zeigt, wie
      stark ein Stabilisator das Rollen verringert.
    </p>
  </description>
  <launchable type="desktop-id">org.seaway.Studio.desktop</launchable>
  <provides>
    <binary>seaway-studio</binary>
    <binary>seaway</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <releases>
    <release version="0.1.0" date="2024-01-01"/>
  </releases>
</component>
