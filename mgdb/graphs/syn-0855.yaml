id: syn-0855
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23970484189515284, volume: 0.23742544289148046,
  height: 0.2972164711295146}
- {id: 1, label: ARM_B, length: 0.17688175315335602, volume: 0.1087866108786611, height: 0.8695652173913044}
- {id: 2, label: LOWBODY, length: 0.06893349181735876, volume: 0.17172616398112706,
  height: 0.694908955778521}
- {id: 3, label: BODY, length: 0.012539163460795632, volume: 0.0114840202973382, height: 0.7971014492753623}
- {id: 4, label: HEAD, length: 0.0737320289666979, volume: 0.12196207602599483, height: 0.9057971014492756}
- {id: 5, label: LEG_A, length: 0.24657864144189925, volume: 0.24285587109409776,
  height: 0.27901234567901223}
- {id: 6, label: ARM_A, length: 0.1816300792647396, volume: 0.10575981483130063, height: 0.8899456521739132}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
