id: syn-2278
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16233030925743341, volume: 0.10966790704205574,
  height: 0.6594634873323398}
- {id: 1, label: LEG_B, length: 0.24684077156980003, volume: 0.2726251491960963, height: 0.27782571182053495}
- {id: 2, label: BODY, length: 0.05671609197070363, volume: 0.055465842870181845,
  height: 0.5909090909090908}
- {id: 3, label: UNLABELED, length: 0.016826051865711848, volume: 0.0019658779751456855,
  height: 0.6885245901639344}
- {id: 4, label: HEAD_UPARM, length: 0.10991049874911264, volume: 0.1915326827213368,
  height: 0.8520276100086279}
- {id: 5, label: LEG_A, length: 0.2466049251905446, volume: 0.2653935266446676, height: 0.2742578644217989}
- {id: 6, label: ARM_A, length: 0.16077135139669377, volume: 0.10334901355051604,
  height: 0.6624441132637854}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
