id: syn-1958
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02268174596428328, volume: 0.001328651418809908,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.017211340813875396, volume: 0.0007592293821770903,
  height: 0.9675324675324675}
- {id: 2, label: ARM_B, length: 0.16052713324278184, volume: 0.08873493404194743,
  height: 0.8935064935064934}
- {id: 3, label: LEG_B, length: 0.24428146827751665, volume: 0.25244376957388254,
  height: 0.26785714285714285}
- {id: 4, label: HEAD, length: 0.07994083432381272, volume: 0.119768435038436, height: 0.9017857142857142}
- {id: 5, label: BODY, length: 0.08673799886391537, volume: 0.19388820347347446, height: 0.6760886172650878}
- {id: 6, label: ARM_A, length: 0.14817691335597866, volume: 0.10610230615924837,
  height: 0.6973026973026972}
- {id: 7, label: LEG_A, length: 0.24044256515783616, volume: 0.2369744709120243, height: 0.26785714285714285}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
