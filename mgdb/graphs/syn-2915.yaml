id: syn-2915
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17050639776836024, volume: 0.08522547259478297,
  height: 0.654054054054054}
- {id: 1, label: BODY, length: 0.018024230650695826, volume: 0.021543985637342906,
  height: 0.777027027027027}
- {id: 2, label: HEAD, length: 0.07074359969650688, volume: 0.10581898827753722, height: 0.8986486486486486}
- {id: 3, label: LEG_B, length: 0.24162802145513065, volume: 0.23751188087443237,
  height: 0.2591591591591591}
- {id: 4, label: LOWBODY, length: 0.07335598158883591, volume: 0.1942126940542824,
  height: 0.6418918918918919}
- {id: 5, label: LOWBODY, length: 0.01764332562366793, volume: 0.013095363818777062,
  height: 0.5135135135135135}
- {id: 6, label: ARM_A, length: 0.19836656315140616, volume: 0.15123033055232865,
  height: 0.7057057057057056}
- {id: 7, label: LEG_A, length: 0.2097318800653964, volume: 0.1913612841905164, height: 0.26689189189189194}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
