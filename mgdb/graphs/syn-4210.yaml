id: syn-4210
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 60
nodes:
- {id: 0, label: LEG_B, length: 0.21017539319984, volume: 0.1611249835720857, height: 0.23038892551087672}
- {id: 1, label: ARM_B, length: 0.17812143505883776, volume: 0.10894992771717703,
  height: 0.8292682926829267}
- {id: 2, label: LEG_A, length: 0.20006461527340486, volume: 0.16033644368510974,
  height: 0.19611074489123273}
- {id: 3, label: BODY_LEGS, length: 0.14025861216222804, volume: 0.35326586936522536,
  height: 0.5609756097560975}
- {id: 4, label: BODY, length: 0.02312170609396138, volume: 0.031278748850046, height: 0.724390243902439}
- {id: 5, label: HEAD, length: 0.0812092997785049, volume: 0.11499540018399264, height: 0.8222996515679443}
- {id: 6, label: ARM_A, length: 0.16704893843322308, volume: 0.07004862662636352,
  height: 0.8554652213188798}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
