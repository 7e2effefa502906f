id: syn-3730
topology: ARM+BODY+BODY_LEGS+HEAD+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together+hands_on_hips+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.20235370131399802, volume: 0.11193134077541711,
  height: 0.7650602409638554}
- {id: 1, label: LOWBODY, length: 0.08835393578617119, volume: 0.16348577601728484,
  height: 0.6633593196314671}
- {id: 2, label: HEAD, length: 0.10731951958772715, volume: 0.12135397911415197, height: 0.8909321496512366}
- {id: 3, label: BODY_LEGS, length: 0.27391694630076263, volume: 0.4028928099867963,
  height: 0.2613531047265987}
- {id: 4, label: UNLABELED, length: 0.019353545090334306, volume: 0.007922218221101908,
  height: 0.783132530120482}
- {id: 5, label: LEG_A, length: 0.23618020855642982, volume: 0.1499819949585884, height: 0.7158634538152612}
- {id: 6, label: BODY, length: 0.07252214336457687, volume: 0.04243188092665947, height: 0.7502738225629791}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
