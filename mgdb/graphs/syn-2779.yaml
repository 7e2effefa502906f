id: syn-2779
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+t_pose+arms_raised+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: t_pose
  left_arm_pose: arms_raised
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19835759054557184, volume: 0.10100573158862333,
  height: 0.7711340206185568}
- {id: 1, label: LEG_B, length: 0.2367004825166964, volume: 0.26332864712879855, height: 0.2342497136311569}
- {id: 2, label: BODY, length: 0.06894074266095501, volume: 0.17735481777873904, height: 0.5876288659793814}
- {id: 3, label: UNLABELED, length: 0.012002932230107672, volume: 0.008435168162647345,
  height: 0.6804123711340206}
- {id: 4, label: LEG_A, length: 0.23670048251669634, volume: 0.25229804260841354,
  height: 0.2342497136311569}
- {id: 5, label: HEAD, length: 0.07591615358817591, volume: 0.11355034065102194, height: 0.7783505154639175}
- {id: 6, label: ARM_A, length: 0.1713816159417968, volume: 0.08402725208175624, height: 0.8456553755522828}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
