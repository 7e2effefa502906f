id: syn-2742
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.015799755477319818, volume: 0.0007514761137949543,
  height: 0.6320987654320986}
- {id: 1, label: UNLABELED, length: 0.025889377251548502, volume: 0.000966183574879227,
  height: 0.6438271604938272}
- {id: 2, label: ARM_B, length: 0.1586345818205621, volume: 0.10263016639828233, height: 0.7671075837742506}
- {id: 3, label: LEG_B, length: 0.238345939247815, volume: 0.25163714439076756, height: 0.29638028050726467}
- {id: 4, label: HEAD, length: 0.07291294647262306, volume: 0.1107890499194847, height: 0.9066358024691359}
- {id: 5, label: BODY, length: 0.07154403833430337, volume: 0.17455716586151368, height: 0.6977880658436214}
- {id: 6, label: LEG_A, length: 0.2445842557949244, volume: 0.25743424584004293, height: 0.2816555872111427}
- {id: 7, label: ARM_A, length: 0.17228910560090394, volume: 0.10123456790123456,
  height: 0.8550174105729661}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
