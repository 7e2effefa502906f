id: syn-3830
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2490
nodes:
- {id: 0, label: UNLABELED, length: 0.05200335012629336, volume: 0.0029795158286778397,
  height: 0.45138888888888884}
- {id: 1, label: LOWARM_A, length: 0.06034706594013424, volume: 0.06455617628801986,
  height: 0.5098379629629629}
- {id: 2, label: LEG_B, length: 0.24998418092571908, volume: 0.1728119180633147, height: 0.2457175925925926}
- {id: 3, label: BODY, length: 0.018932963754912928, volume: 0.01713221601489758,
  height: 0.5416666666666666}
- {id: 4, label: BODY_ARM, length: 0.08490415867179292, volume: 0.18162631905648666,
  height: 0.6590608465608465}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.10617934792855985, volume: 0.19689633767846057,
  height: 0.8750000000000002}
- {id: 6, label: LEG_A, length: 0.2878098110002438, volume: 0.2569832402234637, height: 0.27214170692431555}
- {id: 7, label: ARM_A, length: 0.13983912165234386, volume: 0.10701427684667908,
  height: 0.653409090909091}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
