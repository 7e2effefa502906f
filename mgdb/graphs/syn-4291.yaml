id: syn-4291
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.1485020159005943, volume: 0.10779757294087272, height: 0.7036111111111111}
- {id: 1, label: HEAD, length: 0.08459594597523303, volume: 0.1427833720630003, height: 0.9161324786324786}
- {id: 2, label: BODY_LEGS, length: 0.19055574045645693, volume: 0.42731732507100445,
  height: 0.6252394636015325}
- {id: 3, label: ARM_A, length: 0.13453284818431113, volume: 0.08675445391169637,
  height: 0.7540784832451501}
- {id: 4, label: LEG_B, length: 0.2121783787466855, volume: 0.12212754970307256, height: 0.19801587301587298}
- {id: 5, label: LEG_A, length: 0.20143408233246388, volume: 0.112574231861606, height: 0.20547385620915035}
- {id: 6, label: UNLABELED, length: 0.028200988404255476, volume: 0.0006454944487477409,
  height: 0.6122685185185185}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
