id: syn-2499
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.16450754658863478, volume: 0.09305285222338673,
  height: 0.7179487179487178}
- {id: 1, label: BODY, length: 0.07254173542066283, volume: 0.18004192244347958, height: 0.6474358974358975}
- {id: 2, label: UNLABELED, length: 0.013125350718681827, volume: 0.007860458152418027,
  height: 0.7564102564102564}
- {id: 3, label: HEAD_UPARM, length: 0.2644177938757674, volume: 0.246219493936218,
  height: 0.8882783882783882}
- {id: 4, label: LEG_B, length: 0.2418311820986709, volume: 0.23611319059739483, height: 0.2756410256410256}
- {id: 5, label: LEG_A, length: 0.2435763912975822, volume: 0.23671208264710286, height: 0.26050190943807955}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
