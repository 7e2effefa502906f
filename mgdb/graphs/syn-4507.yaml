id: syn-4507
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1095
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.22890637147511303, volume: 0.2775227371156345,
  height: 0.8771566597653555}
- {id: 1, label: BODY, length: 0.09559204864295584, volume: 0.1660459073191858, height: 0.6602254428341384}
- {id: 2, label: LEG_B, length: 0.3062342936909075, volume: 0.21559116500649633, height: 0.2650563607085346}
- {id: 3, label: LEG_A, length: 0.19311922049998947, volume: 0.24105673451710696,
  height: 0.43246376811594206}
- {id: 4, label: ARM_A, length: 0.1761480656910343, volume: 0.09978345604157644, height: 0.6743522178304787}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
