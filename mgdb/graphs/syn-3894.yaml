id: syn-3894
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1680
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1680
nodes:
- {id: 0, label: LEG_B, length: 0.2249487595411314, volume: 0.26124661246612463, height: 0.29605263157894735}
- {id: 1, label: ARM_B, length: 0.18394921047846116, volume: 0.09769647696476964,
  height: 0.800267269736842}
- {id: 2, label: BODY, length: 0.0419188560279655, volume: 0.08116531165311654, height: 0.7191611842105264}
- {id: 3, label: HEAD, length: 0.07653370486661167, volume: 0.11910569105691057, height: 0.894156346749226}
- {id: 4, label: LEG_A, length: 0.225438638084781, volume: 0.22669376693766938, height: 0.270035885167464}
- {id: 5, label: LOWBODY, length: 0.045052641151051745, volume: 0.09796747967479674,
  height: 0.611842105263158}
- {id: 6, label: ARM_A, length: 0.15741697592747655, volume: 0.08794037940379403,
  height: 0.8271851503759399}
- {id: 7, label: LOWBODY, length: 0.04474121392252112, volume: 0.028184281842818428,
  height: 0.6681286549707603}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 6]
- [4, 5]
- [5, 7]
