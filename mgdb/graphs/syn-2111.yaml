id: syn-2111
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-2
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14548032087626542, volume: 0.08480539470790882,
  height: 0.6878954888752807}
- {id: 1, label: BODY, length: 0.020436772289835224, volume: 0.019277285054606758,
  height: 0.7863849765258215}
- {id: 2, label: HEAD, length: 0.07008916720472955, volume: 0.11932859341786997, height: 0.9077800134138162}
- {id: 3, label: LEG_B, length: 0.2549220258744735, volume: 0.23968335410100416, height: 0.2555955890381045}
- {id: 4, label: LOWBODY, length: 0.07812821669996374, volume: 0.18023895037748294,
  height: 0.6684272300469484}
- {id: 5, label: ARM_A, length: 0.19680052470518136, volume: 0.11654328226929561,
  height: 0.7574823943661971}
- {id: 6, label: LEG_A, length: 0.23414297234955117, volume: 0.24012314007183172,
  height: 0.2754694835680751}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
