# Still-water and wave loads of a loaded box barge (100 x 20 x 12 m, draft 5 m): a lightship
# of 5,000 t spread evenly and 5,250 t of cargo over the middle 40 m, the hand calculation of
# tests/verification/girder_loads_test.cpp. `seaway loads` gives the shear force and bending
# moment at the stations; `--wave 100,4` on a crest amidships (hogging), `--wave 100,4,50` in a
# trough (sagging).
name: box_barge_loads
ship:
  hull: {generate: "box:100,20,5,12", panels: 4000}
  kg: 7 m
  gyradius: [7 m, 28 m, 28 m]
loads:
  stations: [-40 m, -30 m, -20 m, -10 m, 0 m, 10 m, 20 m, 30 m, 40 m]
  neutral_axis: 1 m
  mass_items:
    - {name: lightship, mass: 5000 t, x: [-50 m, 50 m], z: 1 m}
    - {name: cargo, mass: 5250 t, x: [-20 m, 20 m], z: 3 m}
