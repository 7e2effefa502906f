id: syn-2880
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.017030492113208017, volume: 0.0007422330611812108,
  height: 0.6320987654320986}
- {id: 1, label: UNLABELED, length: 0.02790605435199793, volume: 0.0009542996500901284,
  height: 0.6438271604938272}
- {id: 2, label: ARM_B, length: 0.1625062195680898, volume: 0.08928003393065423, height: 0.7657978966620942}
- {id: 3, label: LEG_B, length: 0.25730880256145383, volume: 0.2539497402184286, height: 0.29638028050726467}
- {id: 4, label: BODY, length: 0.011641804738893572, volume: 0.01781359346834906,
  height: 0.7901234567901235}
- {id: 5, label: HEAD_UPARM, length: 0.08080343321446382, volume: 0.14293288092461032,
  height: 0.9012345679012346}
- {id: 6, label: LOWBODY, length: 0.07164479804803121, volume: 0.14303891421906478,
  height: 0.690809327846365}
- {id: 7, label: ARM_A, length: 0.10780635735332986, volume: 0.09818683066482875,
  height: 0.7356902356902355}
- {id: 8, label: LEG_A, length: 0.26335203805053203, volume: 0.2531014738627929, height: 0.2816555872111427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
