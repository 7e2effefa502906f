id: syn-3555
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16324231122267255, volume: 0.1044435091094943, height: 0.9291747888239115}
- {id: 1, label: LEG_B, length: 0.20700982988057307, volume: 0.24730924177740363,
  height: 0.27416724901001627}
- {id: 2, label: LOWBODY, length: 0.06270121177658489, volume: 0.16204678010943419,
  height: 0.6858710562414267}
- {id: 3, label: HEAD, length: 0.10950868583224328, volume: 0.12897600865852923, height: 0.9387464387464387}
- {id: 4, label: LEG_A, length: 0.20668888369459879, volume: 0.23816968312188083,
  height: 0.27416724901001627}
- {id: 5, label: BODY, length: 0.062045570120703365, volume: 0.033371414827731344,
  height: 0.8074074074074074}
- {id: 6, label: ARM_A, length: 0.14713339025212935, volume: 0.08436053153749022,
  height: 0.8677515899738123}
- {id: 7, label: UNLABELED, length: 0.01667690715474029, volume: 0.000601286753652817,
  height: 0.8719135802469136}
- {id: 8, label: UNLABELED, length: 0.024993210065754418, volume: 0.0007215441043833804,
  height: 0.8444444444444444}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
- [6, 8]
- [7, 8]
