id: syn-4341
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_A, length: 0.2621402803640986, volume: 0.1508848985919132, height: 0.19086528388853968}
- {id: 1, label: LEG_A, length: 0.17339847852470794, volume: 0.12776127115359773,
  height: 0.26321321321321317}
- {id: 2, label: LEG_B, length: 0.033486648499194534, volume: 0.011497222581061877,
  height: 0.03678678678678679}
- {id: 3, label: ARM_A, length: 0.15467442133518783, volume: 0.08048055806743315,
  height: 0.7021621621621621}
- {id: 4, label: BODY_LEGS, length: 0.15548769963497663, volume: 0.35421780131765923,
  height: 0.6283783783783784}
- {id: 5, label: HEAD_UPARM, length: 0.08034233476402651, volume: 0.15643973646815656,
  height: 0.9121621621621621}
- {id: 6, label: UNLABELED, length: 0.014913712518293177, volume: 0.00516729104766826,
  height: 0.8108108108108107}
- {id: 7, label: ARM_B, length: 0.12555642435951486, volume: 0.11355122077251001,
  height: 0.7079579579579579}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
