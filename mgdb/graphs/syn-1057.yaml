id: syn-1057
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_crossed+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_crossed
  leg_pose: lunge_l
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.25676554660746975, volume: 0.5073112776457687,
  height: 0.7686567164179102}
- {id: 1, label: LEG_B, length: 0.38457772591439476, volume: 0.26046426613050633,
  height: 0.2672005824535857}
- {id: 2, label: LEG_A, length: 0.35865672747813543, volume: 0.2322244562237251, height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
