id: syn-4046
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1830
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1830
nodes:
- {id: 0, label: ARM_B, length: 0.15760338866882695, volume: 0.08949760161575358,
  height: 0.7746153846153845}
- {id: 1, label: LEG_B, length: 0.24888804871738546, volume: 0.2689977278465034, height: 0.1883720930232558}
- {id: 2, label: BODY, length: 0.012632448851906623, volume: 0.010350921484473617,
  height: 0.62}
- {id: 3, label: HEAD, length: 0.08321305031553171, volume: 0.11196667508204998, height: 0.7899999999999999}
- {id: 4, label: LOWBODY, length: 0.07166429424913423, volume: 0.16599343600100983,
  height: 0.4799999999999999}
- {id: 5, label: LEG_A, length: 0.25172712680996806, volume: 0.2624337288563494, height: 0.20744186046511626}
- {id: 6, label: ARM_A, length: 0.17427164238724693, volume: 0.09075990911386013,
  height: 0.7834482758620688}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
