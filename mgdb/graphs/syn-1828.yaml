id: syn-1828
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1591731290297888, volume: 0.10192569539000193, height: 0.8527777777777775}
- {id: 1, label: LEG_B, length: 0.21949701145044154, volume: 0.23341762303053876,
  height: 0.30567426400759723}
- {id: 2, label: BODY, length: 0.07577526153422531, volume: 0.18780392919665434, height: 0.6739417989417988}
- {id: 3, label: HEAD, length: 0.11601532653878086, volume: 0.1264345458082085, height: 0.9190821256038649}
- {id: 4, label: LEG_A, length: 0.27036614241697476, volume: 0.24858976852752382,
  height: 0.2678289992119779}
- {id: 5, label: ARM_A, length: 0.15917312902978878, volume: 0.10182843804707255,
  height: 0.8527777777777775}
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
