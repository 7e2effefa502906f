id: syn-4621
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1905
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1905
nodes:
- {id: 0, label: BODY, length: 0.04760291872692692, volume: 0.07050528789659224, height: 0.6465355805243446}
- {id: 1, label: HEAD, length: 0.049823822636473454, volume: 0.1015716803760282, height: 0.7407407407407407}
- {id: 2, label: ARM_A, length: 0.17655110750675507, volume: 0.06786133960047003,
  height: 0.8428257781221746}
- {id: 3, label: ARM_B, length: 0.21267850903944657, volume: 0.10671269095182138,
  height: 0.797752808988764}
- {id: 4, label: BODY_LEGS, length: 0.19223686772839607, volume: 0.475470035252644,
  height: 0.4347974123255022}
- {id: 5, label: LEG_A, length: 0.157964684317396, volume: 0.09099588719153937, height: 0.1134831460674157}
- {id: 6, label: LEG_B, length: 0.16314209004460595, volume: 0.08688307873090481,
  height: 0.1157303370786516}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
