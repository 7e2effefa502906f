id: syn-4686
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_B, length: 0.1748333213051376, volume: 0.09997817070508623, height: 0.714624881291548}
- {id: 1, label: LEG_B, length: 0.16630839362393401, volume: 0.10165174998180893,
  height: 0.19888231426692962}
- {id: 2, label: HEAD, length: 0.08718887663476622, volume: 0.13897984428436294, height: 0.9102564102564101}
- {id: 3, label: UNLABELED, length: 0.01581675251376881, volume: 0.003274394237066143,
  height: 0.8076923076923077}
- {id: 4, label: BODY_LEGS, length: 0.1985151432007027, volume: 0.45695990686167504,
  height: 0.5830819507290096}
- {id: 5, label: LEG_A, length: 0.19354277985613666, volume: 0.09910499890853525,
  height: 0.16319444444444448}
- {id: 6, label: ARM_A, length: 0.16379473286555407, volume: 0.10005093502146548,
  height: 0.7094017094017094}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
