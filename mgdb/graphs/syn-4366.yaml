id: syn-4366
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_A, length: 0.16857249058996607, volume: 0.0976546972306877, height: 0.8134398496240601}
- {id: 1, label: HEAD, length: 0.08862698890115207, volume: 0.12415529349410362, height: 0.8874269005847952}
- {id: 2, label: BODY, length: 0.0638829236915842, volume: 0.16827878627269116, height: 0.6654135338345865}
- {id: 3, label: ARM_B, length: 0.189020182700639, volume: 0.10533987014707831, height: 0.6929824561403509}
- {id: 4, label: LEG_A, length: 0.24128342387424348, volume: 0.25480323307274416,
  height: 0.29064327485380115}
- {id: 5, label: LEG_B, length: 0.24861399024241515, volume: 0.24976811978269514,
  height: 0.2719298245614035}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
