id: syn-0671
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+kick_r+arms_raised+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: kick_r
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2760232667003806, volume: 0.23111259904028567,
  height: 0.7864450127877237}
- {id: 1, label: LEG_B, length: 0.22357619500320594, volume: 0.23468362905925677,
  height: 0.34668786433492316}
- {id: 2, label: BODY, length: 0.07025658458184625, volume: 0.17196741435107687, height: 0.5826330532212884}
- {id: 3, label: LEG_A, length: 0.252397945306644, volume: 0.25744894543019753, height: 0.226115978306216}
- {id: 4, label: ARM_A, length: 0.17774600840792343, volume: 0.10478741211918312,
  height: 0.8352941176470589}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
