id: syn-4151
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.15836225943204793, volume: 0.07162534435261708,
  height: 0.8305936073059361}
- {id: 1, label: LEG_B, length: 0.22349421681829193, volume: 0.23539944903581267,
  height: 0.30833934150444603}
- {id: 2, label: BODY, length: 0.023816317414849665, volume: 0.04008264462809917,
  height: 0.793607305936073}
- {id: 3, label: HEAD, length: 0.0841435039716208, volume: 0.1150137741046832, height: 0.9109589041095891}
- {id: 4, label: LOWBODY, length: 0.077576236193082, volume: 0.19834710743801656,
  height: 0.6643835616438357}
- {id: 5, label: LEG_A, length: 0.24562984482305456, volume: 0.2359504132231405, height: 0.263115169964485}
- {id: 6, label: ARM_A, length: 0.18697762134705312, volume: 0.10358126721763086,
  height: 0.7633628793983348}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
