id: syn-2694
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.25034874549578273, volume: 0.2560682265471244, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.17317739693056636, volume: 0.09042204242291713,
  height: 0.8850088183421516}
- {id: 2, label: BODY, length: 0.07457180963702614, volume: 0.19243385086376558, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.07143688436034383, volume: 0.1106494642466652, height: 0.9066358024691359}
- {id: 4, label: LEG_A, length: 0.25690121593645004, volume: 0.26197244697135363,
  height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.17356394763983074, volume: 0.08845396894817407,
  height: 0.8850088183421516}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
