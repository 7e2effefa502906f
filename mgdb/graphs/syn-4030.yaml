id: syn-4030
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_B, length: 0.13847443468238552, volume: 0.060694795687475045,
  height: 0.913223140495868}
- {id: 1, label: HEAD, length: 0.04463827208990426, volume: 0.07134300545720751, height: 0.9183673469387755}
- {id: 2, label: BODY, length: 0.06337990254787128, volume: 0.10009317183548516, height: 0.8536009445100353}
- {id: 3, label: LOWBODY, length: 0.09708852064312941, volume: 0.20617596166644483,
  height: 0.6883116883116883}
- {id: 4, label: LEG_B, length: 0.24056684717386279, volume: 0.23585784639957408,
  height: 0.2922077922077921}
- {id: 5, label: LEG_A, length: 0.21969853641356607, volume: 0.19166777585518435,
  height: 0.532125768967874}
- {id: 6, label: ARM_A, length: 0.18321294294330442, volume: 0.1283109277252762, height: 0.6858766233766235}
- {id: 7, label: UNLABELED, length: 0.012940543505976173, volume: 0.005856515373352854,
  height: 0.5757575757575757}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
