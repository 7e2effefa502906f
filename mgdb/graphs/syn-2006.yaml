id: syn-2006
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1492055960292195, volume: 0.08701854493580598, height: 0.6707543664065404}
- {id: 1, label: BODY, length: 0.01823272747614341, volume: 0.018544935805991435,
  height: 0.7681159420289855}
- {id: 2, label: HEAD, length: 0.07436079079554406, volume: 0.11412268188302423, height: 0.8979066022544284}
- {id: 3, label: LEG_B, length: 0.24722517462054724, volume: 0.2562054208273894, height: 0.25615366919714744}
- {id: 4, label: LOWBODY, length: 0.07426007324027434, volume: 0.1963861150737042,
  height: 0.63768115942029}
- {id: 5, label: ARM_A, length: 0.1998733132623429, volume: 0.09776509747979077, height: 0.8582470669427191}
- {id: 6, label: LEG_A, length: 0.23684232457592863, volume: 0.22995720399429384,
  height: 0.2734069473199908}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
