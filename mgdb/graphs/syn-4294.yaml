id: syn-4294
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.17131205468752267, volume: 0.11249508325685065,
  height: 0.6976372924648786}
- {id: 1, label: BODY, length: 0.0185044084352032, volume: 0.013373541366199029, height: 0.8040123456790124}
- {id: 2, label: LOWBODY, length: 0.1329570401581614, volume: 0.3225383505965648,
  height: 0.6388888888888888}
- {id: 3, label: LEG_B, length: 0.19970594051860285, volume: 0.17267601940474628,
  height: 0.268658810325477}
- {id: 4, label: HEAD, length: 0.08285370189232405, volume: 0.12403304051396354, height: 0.9097222222222221}
- {id: 5, label: ARM_A, length: 0.1208223189030922, volume: 0.07971679559459814, height: 0.734027777777778}
- {id: 6, label: LEG_A, length: 0.02103017097116145, volume: 0.019929198898649535,
  height: 0.47222222222222227}
- {id: 7, label: LEG_B, length: 0.048057475800060014, volume: 0.0298937983479743,
  height: 0.5063657407407407}
- {id: 8, label: LEG_A, length: 0.20475688863387223, volume: 0.12534417202045364,
  height: 0.21018518518518522}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [6, 7]
- [6, 8]
- [7, 8]
