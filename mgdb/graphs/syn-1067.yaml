id: syn-1067
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18170916992898486, volume: 0.10592774465099965,
  height: 0.7343283582089551}
- {id: 1, label: BODY, length: 0.07987088093073404, volume: 0.1934408979305507, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07117929941374529, volume: 0.11925640126271483, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.24815855153349292, volume: 0.25324447562258856,
  height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.1876497296722288, volume: 0.1080322693791652, height: 0.8353944562899783}
- {id: 5, label: LEG_A, length: 0.23143236852081403, volume: 0.22009821115398107,
  height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
