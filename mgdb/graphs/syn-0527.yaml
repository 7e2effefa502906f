id: syn-0527
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.16227482697805665, volume: 0.09902433553885835,
  height: 0.8700590640617902}
- {id: 1, label: LEG_B, length: 0.21848682983908624, volume: 0.23886957496916003,
  height: 0.41504885166857}
- {id: 2, label: BODY, length: 0.07305212694291817, volume: 0.18212403274643937, height: 0.7045383411580594}
- {id: 3, label: HEAD, length: 0.14047612636364143, volume: 0.12078053156891333, height: 0.9502012072434609}
- {id: 4, label: LEG_A, length: 0.2466524977185383, volume: 0.26118649770102054, height: 0.2707022275496952}
- {id: 5, label: ARM_A, length: 0.15905759215775928, volume: 0.09801502747560839,
  height: 0.8700590640617902}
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
