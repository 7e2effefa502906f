id: syn-4302
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 150
nodes:
- {id: 0, label: HEAD, length: 0.07381486513879063, volume: 0.12325551062997261, height: 0.9448213478064225}
- {id: 1, label: ARM_A, length: 0.1181670612650389, volume: 0.08503978087909222, height: 0.7797125483692647}
- {id: 2, label: BODY, length: 0.027958094064020587, volume: 0.02178166166688405,
  height: 0.8594527363184079}
- {id: 3, label: ARM_B, length: 0.19901794580204868, volume: 0.1136037563584192, height: 0.7597014925373134}
- {id: 4, label: BODY_LEGS, length: 0.1423355794198495, volume: 0.37967914438502676,
  height: 0.6712091715336361}
- {id: 5, label: LEG_A, length: 0.22149464898251187, volume: 0.13903743315508021,
  height: 0.24065387348969441}
- {id: 6, label: LEG_B, length: 0.2172118053277398, volume: 0.13760271292552498, height: 0.23980099502487562}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
