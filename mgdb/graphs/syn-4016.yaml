id: syn-4016
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 750
nodes:
- {id: 0, label: BODY_LEGS, length: 0.21735788323104988, volume: 0.15294847920546245,
  height: 0.12273524254821744}
- {id: 1, label: BODY_LEGS, length: 0.2597341293888189, volume: 0.5327126008690254,
  height: 0.5588983050847458}
- {id: 2, label: ARM_B, length: 0.17368520677010724, volume: 0.0952203600248293, height: 0.7057627118644068}
- {id: 3, label: BODY, length: 0.029367099884394253, volume: 0.0223463687150838, height: 0.8576271186440678}
- {id: 4, label: ARM_A, length: 0.1919387974412593, volume: 0.07771570453134699, height: 0.674459380479252}
- {id: 5, label: HEAD, length: 0.07955812207194597, volume: 0.09882060831781503, height: 0.9275808936825886}
- {id: 6, label: LOWBODY, length: 0.04835876121242455, volume: 0.020235878336436995,
  height: 0.8050847457627118}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
