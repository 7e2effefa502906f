id: syn-4327
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 840
nodes:
- {id: 0, label: LEG_A, length: 0.2450483063057305, volume: 0.2550795910443898, height: 0.28441231929604016}
- {id: 1, label: LEG_B, length: 0.2437574926665279, volume: 0.22531383460592727, height: 0.2594594594594594}
- {id: 2, label: LOWBODY, length: 0.08501862305280895, volume: 0.17315905267244727,
  height: 0.6554054054054054}
- {id: 3, label: ARM_A, length: 0.13215156608195086, volume: 0.078685130063414, height: 0.638820638820639}
- {id: 4, label: BODY, length: 0.013883220373046238, volume: 0.010223890254950175,
  height: 0.7702702702702702}
- {id: 5, label: ARM_B, length: 0.1440018914927567, volume: 0.10262715154652517, height: 0.7649823736780259}
- {id: 6, label: HEAD_UPARM, length: 0.09308674884395947, volume: 0.15348777015659376,
  height: 0.891891891891892}
- {id: 7, label: UNLABELED, length: 0.04305215118321948, volume: 0.001423579655752556,
  height: 0.810810810810811}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
