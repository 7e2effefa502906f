id: syn-3860
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_A, length: 0.22595646562237634, volume: 0.24372153545868575,
  height: 0.295766750770956}
- {id: 1, label: LEG_B, length: 0.16295457701381544, volume: 0.23018867924528302,
  height: 0.40440613026819927}
- {id: 2, label: LOWBODY, length: 0.05814741575547332, volume: 0.15003253090435914,
  height: 0.7215836526181353}
- {id: 3, label: LEG_A, length: 0.09059027909337604, volume: 0.02966818477553676,
  height: 0.08045977011494256}
- {id: 4, label: ARM_B, length: 0.16146533089161821, volume: 0.10396877033181522,
  height: 0.6960180623973727}
- {id: 5, label: BODY, length: 0.014539136156178264, volume: 0.02420299284320104,
  height: 0.7950191570881227}
- {id: 6, label: HEAD, length: 0.08755193083724205, volume: 0.12595966167859465, height: 0.8977011494252873}
- {id: 7, label: ARM_A, length: 0.15898736384175136, volume: 0.09082628497072219,
  height: 0.699659429544487}
- {id: 8, label: UNLABELED, length: 0.039807500788168866, volume: 0.001431359791802212,
  height: 0.5268199233716476}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
