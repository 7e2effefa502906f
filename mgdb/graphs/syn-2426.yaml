id: syn-2426
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.030852272426316815, volume: 0.005135175955293762,
  height: 0.5202702702702703}
- {id: 1, label: ARM_B, length: 0.12288821650492308, volume: 0.1113124905603383, height: 0.6933019976498237}
- {id: 2, label: LEG_B, length: 0.03361774667441054, volume: 0.016991391028545536,
  height: 0.5347490347490348}
- {id: 3, label: LEG_A, length: 0.16352766272388936, volume: 0.09477420329255398,
  height: 0.37342342342342333}
- {id: 4, label: LEG_B, length: 0.05809795730126715, volume: 0.11304938830992296,
  height: 0.5504504504504505}
- {id: 5, label: BODY, length: 0.05660720625289881, volume: 0.12505663797009514, height: 0.6883701883701884}
- {id: 6, label: UNLABELED, length: 0.011466387340863114, volume: 0.0037003473795499163,
  height: 0.7702702702702702}
- {id: 7, label: HEAD, length: 0.08333503098583686, volume: 0.14423803050898654, height: 0.891891891891892}
- {id: 8, label: LEG_A, length: 0.234049304795157, volume: 0.28658812868146805, height: 0.29738922596065454}
- {id: 9, label: ARM_A, length: 0.1497891089864792, volume: 0.09530282434677541, height: 0.8620689655172418}
- {id: 10, label: UNLABELED, length: 0.02383057288176103, volume: 0.0014348285757438454,
  height: 0.8648648648648649}
- {id: 11, label: UNLABELED, length: 0.03193853312619694, volume: 0.002416553390726476,
  height: 0.8571428571428571}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
- [9, 10]
- [9, 11]
- [10, 11]
