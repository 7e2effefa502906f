id: syn-0629
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.20950240858471525, volume: 0.11747882521174788,
  height: 0.7664452877925364}
- {id: 1, label: BODY, length: 0.08264811696536607, volume: 0.1896381036189638, height: 0.6458781362007168}
- {id: 2, label: LEG_B, length: 0.23823411753322055, volume: 0.24155758442415576,
  height: 0.265704584040747}
- {id: 3, label: HEAD_UPARM, length: 0.2294360961154174, volume: 0.2257177428225718,
  height: 0.9418010752688174}
- {id: 4, label: LEG_A, length: 0.24017926080128082, volume: 0.22560774392256075,
  height: 0.2655389457120377}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
