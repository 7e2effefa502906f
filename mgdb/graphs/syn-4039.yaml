id: syn-4039
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1620
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1620
nodes:
- {id: 0, label: ARM_B, length: 0.18448693775084513, volume: 0.11847201816481903,
  height: 0.8163371488033296}
- {id: 1, label: HEAD, length: 0.08806387376576956, volume: 0.12020836115934287, height: 0.8867383512544802}
- {id: 2, label: LOWBODY, length: 0.054860493410282325, volume: 0.1393081340991051,
  height: 0.6048387096774194}
- {id: 3, label: BODY, length: 0.027113581084813147, volume: 0.03392547081608121,
  height: 0.7279569892473117}
- {id: 4, label: LEG_B, length: 0.24805909640042934, volume: 0.2611192734072392, height: 0.2918586789554532}
- {id: 5, label: ARM_A, length: 0.15205466177545932, volume: 0.07185788700414052,
  height: 0.8617204301075269}
- {id: 6, label: LEG_A, length: 0.24536135581240123, volume: 0.2551088553492721, height: 0.28995601173020524}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
