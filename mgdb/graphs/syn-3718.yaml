id: syn-3718
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.1731234133015637, volume: 0.11424739376943242, height: 0.7679144385026738}
- {id: 1, label: LEG_B, length: 0.20480733684420327, volume: 0.22160580381637507,
  height: 0.4467787114845938}
- {id: 2, label: BODY, length: 0.07209221676120564, volume: 0.15527647381576543, height: 0.6536764705882353}
- {id: 3, label: HEAD_UPARM, length: 0.17627483279094489, volume: 0.14460769371456442,
  height: 0.9199346405228757}
- {id: 4, label: LEG_A, length: 0.2414068699780743, volume: 0.27123087240139004, height: 0.2660633484162895}
- {id: 5, label: ARM_A, length: 0.10208166970348515, volume: 0.08992257513869414,
  height: 0.835294117647059}
- {id: 6, label: UNLABELED, length: 0.030213660620522984, volume: 0.0031091873437785775,
  height: 0.9235294117647059}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
