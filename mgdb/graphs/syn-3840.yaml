id: syn-3840
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 60
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09019361177381, volume: 0.1767689576464621,
  height: 0.9041095890410958}
- {id: 1, label: LOWARM_A, length: 0.07088168684253227, volume: 0.023078873953842255,
  height: 0.5529265255292651}
- {id: 2, label: UNLABELED, length: 0.022759321794453356, volume: 0.0034237889931524224,
  height: 0.6381278538812786}
- {id: 3, label: LEG_A, length: 0.05346732173731677, volume: 0.026249048947501904,
  height: 0.5787671232876712}
- {id: 4, label: ARM_A, length: 0.07508804640396781, volume: 0.06923662186152675,
  height: 0.7435312024353121}
- {id: 5, label: BODY_ARM, length: 0.10686082647810466, volume: 0.237509510524981,
  height: 0.6980929358044589}
- {id: 6, label: BODY, length: 0.06090828545377223, volume: 0.03829571392340858, height: 0.6265854895991883}
- {id: 7, label: LEG_B, length: 0.2016989637844142, volume: 0.14620847070758305, height: 0.2793690327936903}
- {id: 8, label: LEG_A, length: 0.023552414124800528, volume: 0.01521683996956632,
  height: 0.5136986301369862}
- {id: 9, label: LOWBODY, length: 0.023960314293251014, volume: 0.026249048947501904,
  height: 0.5559360730593607}
- {id: 10, label: LEG_B, length: 0.27062920731357726, volume: 0.2377631245244738,
  height: 0.2632857281647721}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 7]
- [1, 8]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 8]
- [3, 9]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 9]
- [5, 10]
- [6, 9]
- [6, 10]
- [7, 8]
- [8, 9]
- [9, 10]
