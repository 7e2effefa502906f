id: syn-4549
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 555
nodes:
- {id: 0, label: ARM_B, length: 0.14922108214763138, volume: 0.10874042342861849,
  height: 0.6784079601990051}
- {id: 1, label: UNLABELED, length: 0.03461522270328428, volume: 0.0026361314770574178,
  height: 0.47844112769485897}
- {id: 2, label: LEG_B, length: 0.07621588791413869, volume: 0.08287338330999257,
  height: 0.5182421227197347}
- {id: 3, label: BODY, length: 0.04937982526473309, volume: 0.08929895378532002, height: 0.7158651188501935}
- {id: 4, label: HEAD_UPARM, length: 0.0896411061019944, volume: 0.1761265343108987,
  height: 0.8880597014925373}
- {id: 5, label: LEG_A, length: 0.2145159726483905, volume: 0.16838289809704254, height: 0.2690831556503198}
- {id: 6, label: UNLABELED, length: 0.013629590701926984, volume: 0.008649806409094652,
  height: 0.5389718076285241}
- {id: 7, label: LOWBODY, length: 0.03222775130324575, volume: 0.0513221846939616,
  height: 0.6044776119402986}
- {id: 8, label: LEG_A, length: 0.24165082253442854, volume: 0.20141692066891834,
  height: 0.26040848389630794}
- {id: 9, label: ARM_A, length: 0.09890273868022634, volume: 0.11055276381909547,
  height: 0.6603648424543948}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 7]
- [3, 9]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 9]
