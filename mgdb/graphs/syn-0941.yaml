id: syn-0941
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17797741969311157, volume: 0.10833041652082603,
  height: 0.8367254635911351}
- {id: 1, label: BODY, length: 0.08023512572952618, volume: 0.19250962548127407, height: 0.650186567164179}
- {id: 2, label: HEAD, length: 0.07150390694644058, volume: 0.11961848092404619, height: 0.8945273631840797}
- {id: 3, label: LEG_B, length: 0.2492902588668609, volume: 0.25210010500525026, height: 0.2672005824535857}
- {id: 4, label: ARM_A, length: 0.18850549133694786, volume: 0.10780539026951347,
  height: 0.8353944562899783}
- {id: 5, label: LEG_A, length: 0.2324877974271129, volume: 0.21963598179908994, height: 0.28139788860575166}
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
