id: syn-4437
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:3000
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 3000
nodes:
- {id: 0, label: UNLABELED, length: 0.02477842395978033, volume: 0.0008004268943436499,
  height: 0.7588888888888888}
- {id: 1, label: ARM_B, length: 0.1682916065677136, volume: 0.09378335112059764, height: 0.771904761904762}
- {id: 2, label: LEG_B, length: 0.25882960716479614, volume: 0.25280149413020275,
  height: 0.27304347826086944}
- {id: 3, label: LOWBODY, length: 0.08557096927886179, volume: 0.19797225186766274,
  height: 0.6533333333333333}
- {id: 4, label: BODY, length: 0.02247000609417657, volume: 0.02374599786552828, height: 0.7755555555555556}
- {id: 5, label: HEAD, length: 0.08317765518956767, volume: 0.14474386339381004, height: 0.8997222222222222}
- {id: 6, label: LEG_A, length: 0.24314524449362354, volume: 0.21237993596584845,
  height: 0.26242424242424234}
- {id: 7, label: ARM_A, length: 0.11373648725148032, volume: 0.0737726787620064, height: 0.7066666666666667}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 7]
