id: syn-0791
topology: ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+knee_raised_l+hand_on_belly_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: knee_raised_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.20253796786437964, volume: 0.10589858571921353,
  height: 0.8422448077772869}
- {id: 1, label: LOWARM_A, length: 0.09055445711653207, volume: 0.17937219730941703,
  height: 0.684931506849315}
- {id: 2, label: LEG_B, length: 0.33472688282709817, volume: 0.2838909968954812, height: 0.2762091137824993}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10442634805698234, volume: 0.19949407841784522,
  height: 0.8904109589041096}
- {id: 4, label: LEG_A, length: 0.26775434413500787, volume: 0.231344141658043, height: 0.45308219178082193}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
