id: syn-4065
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2220
nodes:
- {id: 0, label: UNLABELED, length: 0.02401013568224404, volume: 0.0010251153254741158,
  height: 0.9847417840375586}
- {id: 1, label: ARM_B, length: 0.1804996334694023, volume: 0.10174269605330599, height: 0.8165985158261398}
- {id: 2, label: LEG_B, length: 0.20298490970872646, volume: 0.17619169656586364,
  height: 0.22201630837657527}
- {id: 3, label: LEG_A, length: 0.2218175147895014, volume: 0.16901588928754485, height: 0.21795774647887328}
- {id: 4, label: BODY_LEGS, length: 0.13852612613950172, volume: 0.3523833931317273,
  height: 0.5380281690140845}
- {id: 5, label: HEAD, length: 0.08752389889746233, volume: 0.10776524859046643, height: 0.8371478873239437}
- {id: 6, label: ARM_A, length: 0.14463778131316188, volume: 0.09187596104561763,
  height: 0.8215962441314554}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
