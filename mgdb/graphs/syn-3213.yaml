id: syn-3213
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LOWARM_A, length: 0.08617758213860195, volume: 0.0880758807588076,
  height: 0.5245901639344261}
- {id: 1, label: LEG_B, length: 0.25326825988094337, volume: 0.2681500499215519, height: 0.26398646890450167}
- {id: 2, label: BODY, length: 0.04136623316603342, volume: 0.06746541149622022, height: 0.6311475409836066}
- {id: 3, label: HEAD_UPARM, length: 0.10841172008617275, volume: 0.19490800171159609,
  height: 0.8442622950819673}
- {id: 4, label: LOWBODY, length: 0.023379763788702847, volume: 0.028170018542290686,
  height: 0.5464480874316939}
- {id: 5, label: ARM_A, length: 0.2288604828349878, volume: 0.09513621452003994, height: 0.8068772491003599}
- {id: 6, label: LEG_A, length: 0.2585359581045578, volume: 0.25809442304949365, height: 0.2616741182314952}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
