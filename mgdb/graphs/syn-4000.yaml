id: syn-4000
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 450
nodes:
- {id: 0, label: LEG_A, length: 0.26588298354759976, volume: 0.2413746630727763, height: 0.28797564687975646}
- {id: 1, label: LEG_B, length: 0.23227452018460645, volume: 0.2431266846361186, height: 0.35653461680858944}
- {id: 2, label: LOWBODY, length: 0.08014268213257067, volume: 0.20390835579514827,
  height: 0.6719353705655076}
- {id: 3, label: BODY, length: 0.022531444297824502, volume: 0.02291105121293801,
  height: 0.7865296803652967}
- {id: 4, label: ARM_A, length: 0.16879501944980305, volume: 0.07412398921832886,
  height: 0.7558708414872798}
- {id: 5, label: ARM_B, length: 0.1455683395675146, volume: 0.09757412398921834, height: 0.7675203494143339}
- {id: 6, label: HEAD, length: 0.08480501082008096, volume: 0.11698113207547171, height: 0.9041095890410958}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
