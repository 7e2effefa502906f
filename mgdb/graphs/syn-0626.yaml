id: syn-0626
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.19081142071825372, volume: 0.11429837191272565,
  height: 0.8072088444646374}
- {id: 1, label: LEG_B, length: 0.2845137006676427, volume: 0.259275667294274, height: 0.27758215962441324}
- {id: 2, label: BODY, length: 0.0741724660232785, volume: 0.15882157492524088, height: 0.6978537894030853}
- {id: 3, label: HEAD_UPARM, length: 0.2138591493406534, volume: 0.22948277771624764,
  height: 0.9450577337901283}
- {id: 4, label: LEG_A, length: 0.23664326325017163, volume: 0.2381216081515118, height: 0.46891102713844046}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
