id: syn-3965
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3720
nodes:
- {id: 0, label: LEG_B, length: 0.16286248479753915, volume: 0.10414746543778801,
  height: 0.13638124757845793}
- {id: 1, label: BODY_LEGS, length: 0.1892497731874181, volume: 0.4672811059907834,
  height: 0.4831460674157302}
- {id: 2, label: LEG_A, length: 0.16433848318264963, volume: 0.1009874917709019, height: 0.13599380085238275}
- {id: 3, label: ARM_B, length: 0.203491021860325, volume: 0.09532587228439762, height: 0.8370182433248762}
- {id: 4, label: BODY, length: 0.015324025908131459, volume: 0.013824884792626727,
  height: 0.686641697877653}
- {id: 5, label: HEAD, length: 0.09009870080510135, volume: 0.1173140223831468, height: 0.7860174781523095}
- {id: 6, label: ARM_A, length: 0.17463551025883525, volume: 0.1011191573403555, height: 0.787720706260032}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
