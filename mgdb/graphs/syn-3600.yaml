id: syn-3600
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_l+knee_raised_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.21086653277275855, volume: 0.11057368517724851,
  height: 0.827099827099827}
- {id: 1, label: LEG_B, length: 0.25455265205148275, volume: 0.2730055715422764, height: 0.22850297850297846}
- {id: 2, label: LOWBODY, length: 0.07027526118695195, volume: 0.154656217473826,
  height: 0.5656565656565656}
- {id: 3, label: BODY, length: 0.01626024121018731, volume: 0.015428886303802118,
  height: 0.6565656565656566}
- {id: 4, label: HEAD, length: 0.08489547084197203, volume: 0.12318618747321373, height: 0.7571796395325807}
- {id: 5, label: LEG_A, length: 0.2107866104932937, volume: 0.22861691054919486, height: 0.3836780503447169}
- {id: 6, label: ARM_A, length: 0.15236323144335387, volume: 0.09453254148043837,
  height: 0.6411736411736411}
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
