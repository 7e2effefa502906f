id: syn-4675
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_B, length: 0.18611511285931465, volume: 0.10837257210123603,
  height: 0.7981118373275237}
- {id: 1, label: LEG_B, length: 0.22862484218876622, volume: 0.17775161859917601,
  height: 0.2143575674439873}
- {id: 2, label: HEAD, length: 0.07828900865557131, volume: 0.12544143613890524, height: 0.8943758573388202}
- {id: 3, label: BODY, length: 0.10627313079638301, volume: 0.2996615656268394, height: 0.6298085525138666}
- {id: 4, label: LEG_A, length: 0.22696030830442585, volume: 0.17914949970570926,
  height: 0.23907505388986877}
- {id: 5, label: ARM_A, length: 0.17373759719553883, volume: 0.1096233078281342, height: 0.8560956790123456}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
