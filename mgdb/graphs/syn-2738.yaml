id: syn-2738
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19597267127679155, volume: 0.15043312909359813,
  height: 0.705955955955956}
- {id: 1, label: LEG_B, length: 0.22438477708141175, volume: 0.1990281005704627, height: 0.24722396815420064}
- {id: 2, label: UNLABELED, length: 0.013641148484274852, volume: 0.009824635537713922,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.06591205231713765, volume: 0.16247623072047326, height: 0.6427364864864864}
- {id: 4, label: HEAD, length: 0.08124733752438831, volume: 0.1137756180012677, height: 0.8843843843843843}
- {id: 5, label: LOWBODY, length: 0.018752759100300158, volume: 0.021867737164589056,
  height: 0.5202702702702703}
- {id: 6, label: ARM_A, length: 0.1960971343327881, volume: 0.15148954151700822, height: 0.7057057057057056}
- {id: 7, label: LEG_A, length: 0.20399211988290764, volume: 0.19110500739488695,
  height: 0.26689189189189194}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
