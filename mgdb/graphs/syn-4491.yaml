id: syn-4491
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2715
nodes:
- {id: 0, label: LEG_A, length: 0.2700356443479235, volume: 0.22370506297439316, height: 0.37052092743149656}
- {id: 1, label: BODY_LEGS, length: 0.09254130652225534, volume: 0.20452081074318124,
  height: 0.8286008230452675}
- {id: 2, label: LEG_B, length: 0.1812168494633804, volume: 0.20218533655851195, height: 0.5094966761633427}
- {id: 3, label: ARM_B, length: 0.19057826376292847, volume: 0.12002669113353906,
  height: 0.7939643347050753}
- {id: 4, label: ARM_A, length: 0.15578032796193797, volume: 0.10392860121778295,
  height: 0.7690740740740739}
- {id: 5, label: HEAD, length: 0.10984760794157443, volume: 0.14563349737259154, height: 0.947276688453159}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
