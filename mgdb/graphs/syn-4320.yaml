id: syn-4320
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.1206949658973281, volume: 0.11391765597373074, height: 0.706081081081081}
- {id: 1, label: LEG_A, length: 0.2454595452559484, volume: 0.2149532710280374, height: 0.24575738529226893}
- {id: 2, label: HEAD, length: 0.09427509190133278, volume: 0.14624905279110886, height: 0.891891891891892}
- {id: 3, label: UNLABELED, length: 0.013094456396444463, volume: 0.007703965647890882,
  height: 0.7702702702702702}
- {id: 4, label: BODY, length: 0.09828628650848231, volume: 0.16456175801970194, height: 0.6551238738738738}
- {id: 5, label: LEG_A, length: 0.2279507209813614, volume: 0.18060116190957312, height: 0.24522083058668423}
- {id: 6, label: LEG_B, length: 0.014416017191840186, volume: 0.01717605455923213,
  height: 0.53003003003003}
- {id: 7, label: ARM_A, length: 0.07744671955507083, volume: 0.08348067693862087,
  height: 0.7436186186186188}
- {id: 8, label: LOWBODY, length: 0.05948551901651143, volume: 0.060242485476130335,
  height: 0.6081081081081082}
- {id: 9, label: LOWARM_A, length: 0.048890677295679856, volume: 0.01111391765597373,
  height: 0.6086086086086087}
edges:
- [0, 3]
- [0, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 6]
- [4, 8]
- [5, 6]
- [6, 8]
- [7, 8]
- [7, 9]
- [8, 9]
