id: syn-3811
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1830
nodes:
- {id: 0, label: ARM_A, length: 0.1412266091090699, volume: 0.08651199370821865, height: 0.7251950947603121}
- {id: 1, label: BODY, length: 0.03472387480038564, volume: 0.048892384322978114,
  height: 0.7884615384615384}
- {id: 2, label: HEAD_UPARM, length: 0.08571740951310164, volume: 0.1431380259535981,
  height: 0.9102564102564104}
- {id: 3, label: BODY_LEGS, length: 0.14352023780444664, volume: 0.32507537029754885,
  height: 0.608974358974359}
- {id: 4, label: LEG_A, length: 0.2401543836350663, volume: 0.15375540699960677, height: 0.21410256410256406}
- {id: 5, label: ARM_B, length: 0.12202365404517836, volume: 0.09450779918731157,
  height: 0.6769230769230771}
- {id: 6, label: LEG_B, length: 0.2326338310927515, volume: 0.14811901953073797, height: 0.21992110453648905}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
