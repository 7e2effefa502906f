id: syn-1422
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16692961267672146, volume: 0.09594826448462451,
  height: 0.7054673721340388}
- {id: 1, label: LEG_B, length: 0.24837874535961996, volume: 0.22251550745677706,
  height: 0.25685425685425683}
- {id: 2, label: LOWBODY, length: 0.0838865443562057, volume: 0.22924640358981124,
  height: 0.6753246753246753}
- {id: 3, label: BODY, length: 0.01568355704669075, volume: 0.010030355021776427,
  height: 0.8037518037518038}
- {id: 4, label: HEAD, length: 0.07426408660098145, volume: 0.11666886630592581, height: 0.9090909090909088}
- {id: 5, label: LEG_A, length: 0.2501459093225028, volume: 0.2362412564339448, height: 0.26300909974379355}
- {id: 6, label: ARM_A, length: 0.16071154463727785, volume: 0.08934934670714001,
  height: 0.7230983302411874}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
