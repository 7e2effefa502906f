id: syn-4148
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.1818362806060856, volume: 0.08970491803278689, height: 0.7676767676767676}
- {id: 1, label: BODY, length: 0.018602540954666534, volume: 0.017311475409836064,
  height: 0.7468354430379746}
- {id: 2, label: HEAD, length: 0.08291818950419554, volume: 0.1142295081967213, height: 0.8601969057665259}
- {id: 3, label: LEG_B, length: 0.18846193525376667, volume: 0.1543606557377049, height: 0.20898485976669148}
- {id: 4, label: BODY_LEGS, length: 0.135900849506599, volume: 0.35842622950819675,
  height: 0.5759493670886076}
- {id: 5, label: LEG_A, length: 0.1946256847613617, volume: 0.1539672131147541, height: 0.2386007894378658}
- {id: 6, label: ARM_A, length: 0.19765451941332482, volume: 0.112, height: 0.8750181871089769}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
