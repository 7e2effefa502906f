id: syn-0620
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.21057158280438593, volume: 0.1882637894968623, height: 0.39468828627341357}
- {id: 1, label: ARM_B, length: 0.19290469623161258, volume: 0.16239128041396014,
  height: 0.7343444227005871}
- {id: 2, label: BODY, length: 0.06949910612173132, volume: 0.14818892436419687, height: 0.6775230640201286}
- {id: 3, label: HEAD, length: 0.0819741575760182, volume: 0.1180226797313663, height: 0.896404109589041}
- {id: 4, label: ARM_A, length: 0.20071248639666556, volume: 0.16965760211383907,
  height: 0.7220542015062563}
- {id: 5, label: LEG_A, length: 0.2443379708695864, volume: 0.21347572387977543, height: 0.2565302475963583}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
