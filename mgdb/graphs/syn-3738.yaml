id: syn-3738
topology: ARM+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.24876245412396392, volume: 0.2281298484306003,
  height: 0.8821178821178822}
- {id: 1, label: LOWBODY, length: 0.011936130273734453, volume: 0.015813342881012056,
  height: 0.7258297258297258}
- {id: 2, label: LOWBODY, length: 0.06402182808073491, volume: 0.12966941162429885,
  height: 0.6105339105339106}
- {id: 3, label: LEG_B, length: 0.2309064715505926, volume: 0.2513426423200859, height: 0.25564652738565785}
- {id: 4, label: BODY, length: 0.019101094596583067, volume: 0.013426423200859293,
  height: 0.7326839826839826}
- {id: 5, label: LEG_A, length: 0.2088857327156091, volume: 0.1961451247165533, height: 0.2595990965556184}
- {id: 6, label: ARM_A, length: 0.16724650418705572, volume: 0.12847595178422247,
  height: 0.6743970315398887}
- {id: 7, label: LOWBODY, length: 0.04913978447172607, volume: 0.036997255042367824,
  height: 0.7064935064935064}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
