id: syn-0182
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1745524335707619, volume: 0.09739575493000152, height: 0.862931307375752}
- {id: 1, label: LEG_B, length: 0.22658875726169594, volume: 0.2482312208339606, height: 0.2739343116701607}
- {id: 2, label: BODY, length: 0.07741955410950316, volume: 0.19373776908023485, height: 0.6920077972709553}
- {id: 3, label: HEAD, length: 0.11759786828764324, volume: 0.12577148878518743, height: 0.9382716049382718}
- {id: 4, label: LEG_A, length: 0.2265887572616959, volume: 0.23852175222038238, height: 0.2737013743303051}
- {id: 5, label: ARM_A, length: 0.17725262950869966, volume: 0.09634201415023334,
  height: 0.862931307375752}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
