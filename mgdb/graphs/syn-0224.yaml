id: syn-0224
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.17659741284843944, volume: 0.10673638880344509,
  height: 0.8008290936498966}
- {id: 1, label: LEG_B, length: 0.25792277763482807, volume: 0.22992925253768073,
  height: 0.2648835202761}
- {id: 2, label: BODY, length: 0.09376358647171994, volume: 0.21793294370962782, height: 0.6727740276438444}
- {id: 3, label: HEAD_UPARM, length: 0.21809772775500988, volume: 0.2114733928022147,
  height: 0.9565877352762596}
- {id: 4, label: LEG_A, length: 0.25361849529000274, volume: 0.23392802214703168,
  height: 0.2743950039032006}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
