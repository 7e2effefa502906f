id: syn-4487
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 375
nodes:
- {id: 0, label: BODY_LEGS, length: 0.24810006257513612, volume: 0.22453743731627182,
  height: 0.30016583747927017}
- {id: 1, label: LOWBODY, length: 0.07889225325189683, volume: 0.2227217707072454,
  height: 0.7164179104477612}
- {id: 2, label: LEG_A, length: 0.1958064142701543, volume: 0.20127961265779007, height: 0.4034373586612391}
- {id: 3, label: ARM_B, length: 0.16603856366526404, volume: 0.11568390108939997,
  height: 0.7761194029850746}
- {id: 4, label: BODY, length: 0.0253193056932698, volume: 0.024900570638077123, height: 0.8296019900497511}
- {id: 5, label: ARM_A, length: 0.15036304714937365, volume: 0.08507694968009683,
  height: 0.829452736318408}
- {id: 6, label: HEAD, length: 0.06926732878013422, volume: 0.12035275808403943, height: 0.9271822704658526}
- {id: 7, label: UNLABELED, length: 0.02116481224953593, volume: 0.0009510634618710012,
  height: 0.7985074626865671}
- {id: 8, label: UNLABELED, length: 0.04504821236523532, volume: 0.0044959363652083695,
  height: 0.8078358208955223}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
