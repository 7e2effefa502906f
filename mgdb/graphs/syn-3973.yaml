id: syn-3973
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3960
nodes:
- {id: 0, label: HEAD, length: 0.09316992281892605, volume: 0.12196382428940569, height: 0.7643072289156627}
- {id: 1, label: ARM_B, length: 0.16908609855299825, volume: 0.09560723514211886,
  height: 0.8175559380378659}
- {id: 2, label: ARM_A, length: 0.2032998799927191, volume: 0.09935400516795866, height: 0.8189006024096386}
- {id: 3, label: BODY_LEGS, length: 0.13828721168289804, volume: 0.3711886304909561,
  height: 0.524278933917488}
- {id: 4, label: LEG_B, length: 0.1966742651765186, volume: 0.14935400516795866, height: 0.1959839357429719}
- {id: 5, label: LEG_A, length: 0.1994826217759401, volume: 0.16253229974160208, height: 0.1822145725760183}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
