id: syn-3214
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.1212499768645331, volume: 0.10113916256157635, height: 0.8465165007857518}
- {id: 1, label: UNLABELED, length: 0.017073395665719422, volume: 0.001000615763546798,
  height: 0.957831325301205}
- {id: 2, label: HEAD_UPARM, length: 0.14347475719715092, volume: 0.140932881773399,
  height: 0.9231408392189447}
- {id: 3, label: LEG_B, length: 0.20720816832372912, volume: 0.244996921182266, height: 0.41231593038821956}
- {id: 4, label: BODY, length: 0.08382267920895897, volume: 0.18388238916256155, height: 0.668925702811245}
- {id: 5, label: LEG_A, length: 0.23243771648269648, volume: 0.24291871921182262,
  height: 0.26189372876119865}
- {id: 6, label: ARM_A, length: 0.16487786890577166, volume: 0.08435960591133004,
  height: 0.8316695352839931}
- {id: 7, label: UNLABELED, length: 0.014332763374426193, volume: 0.00030788177339901473,
  height: 0.8283132530120483}
- {id: 8, label: UNLABELED, length: 0.015522673977014057, volume: 0.0004618226600985221,
  height: 0.8192771084337349}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
