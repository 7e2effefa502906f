id: syn-4141
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.18727965543792605, volume: 0.09726282221631677,
  height: 0.7592905405405405}
- {id: 1, label: HEAD, length: 0.09618377434392526, volume: 0.12689343608822748, height: 0.8776671408250356}
- {id: 2, label: BODY_LEGS, length: 0.13438747836413825, volume: 0.3591549295774648,
  height: 0.5748873873873873}
- {id: 3, label: LEG_B, length: 0.1945909208217344, volume: 0.15692266808397554, height: 0.17709815078236124}
- {id: 4, label: ARM_A, length: 0.19211937690163322, volume: 0.10736114802019665,
  height: 0.8585304054054054}
- {id: 5, label: LEG_A, length: 0.19543879413064275, volume: 0.15240499601381877,
  height: 0.20884520884520877}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
