id: syn-1200
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.09678797247954306, volume: 0.08254161945437113,
  height: 0.6330114135206321}
- {id: 1, label: LOWBODY, length: 0.06878641429954599, volume: 0.03808942735117232,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.07133738525145698, volume: 0.059443911792905084,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.023419103545015623, volume: 0.015514686655626254,
  height: 0.7656716417910446}
- {id: 4, label: LOWBODY, length: 0.06717019367679058, volume: 0.1283883901333566,
  height: 0.6636460554371002}
- {id: 5, label: LEG_B, length: 0.23187946964065348, volume: 0.2176414189837009, height: 0.2675646159446669}
- {id: 6, label: HEAD, length: 0.07029103928014324, volume: 0.1258607164647433, height: 0.8875932835820896}
- {id: 7, label: LEG_A, length: 0.22460878968904513, volume: 0.23943170923036697,
  height: 0.2878464818763325}
- {id: 8, label: ARM_A, length: 0.14571963213780578, volume: 0.09308811993375753,
  height: 0.8631840796019898}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [4, 8]
- [5, 7]
- [6, 8]
