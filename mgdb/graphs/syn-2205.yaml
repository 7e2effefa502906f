id: syn-2205
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1663847196811496, volume: 0.1120104841196423, height: 0.8616152450090744}
- {id: 1, label: LEG_B, length: 0.24121532836700632, volume: 0.25624421831637373,
  height: 0.2837171052631579}
- {id: 2, label: BODY, length: 0.07226740415586375, volume: 0.14145852605612086, height: 0.6850877192982456}
- {id: 3, label: HEAD, length: 0.14003639189748418, volume: 0.1435399321615788, height: 0.930921052631579}
- {id: 4, label: LEG_A, length: 0.21371143621734648, volume: 0.23897625655257476,
  height: 0.48026315789473684}
- {id: 5, label: ARM_A, length: 0.1663847196811496, volume: 0.10777058279370952, height: 0.8611615245009075}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
