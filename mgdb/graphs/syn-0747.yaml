id: syn-0747
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15327979565012378, volume: 0.09770565193060995,
  height: 0.6775}
- {id: 1, label: HEAD, length: 0.08450118684364837, volume: 0.11617235590374929, height: 0.8895833333333334}
- {id: 2, label: BODY, length: 0.08580912981440147, volume: 0.20369334079462784, height: 0.6337890625}
- {id: 3, label: LEG_B, length: 0.23466992207549559, volume: 0.2568550643536654, height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.20515400135566098, volume: 0.09848908785674314,
  height: 0.860267857142857}
- {id: 5, label: LEG_A, length: 0.23658596426066983, volume: 0.22708449916060436,
  height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
