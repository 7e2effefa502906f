id: syn-4589
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 645
nodes:
- {id: 0, label: LOWARM_A, length: 0.061362404717538004, volume: 0.06267029972752045,
  height: 0.5098765432098765}
- {id: 1, label: LEG_B, length: 0.24767638643731266, volume: 0.18447602916267766,
  height: 0.26704240472356405}
- {id: 2, label: UNLABELED, length: 0.012483665695252643, volume: 0.003166654392812431,
  height: 0.5555555555555555}
- {id: 3, label: BODY_ARM, length: 0.10418948801422817, volume: 0.24876647764931142,
  height: 0.6790123456790125}
- {id: 4, label: LEG_A, length: 0.29311893245314685, volume: 0.2566462920686354, height: 0.2685185185185185}
- {id: 5, label: HEAD_UPARM, length: 0.09752228457315262, volume: 0.16606524780911702,
  height: 0.8950617283950616}
- {id: 6, label: ARM_A, length: 0.15587386687768867, volume: 0.07703070918329774,
  height: 0.6918328584995251}
- {id: 7, label: UNLABELED, length: 0.027772971231680467, volume: 0.0011782900066278812,
  height: 0.5333333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [6, 7]
