id: syn-0401
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15672874843560597, volume: 0.10734149054505007,
  height: 0.7562162162162162}
- {id: 1, label: LEG_B, length: 0.2617004354181663, volume: 0.2451612903225807, height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.07690400893747379, volume: 0.1869855394883204, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.08250417758797857, volume: 0.12002224694104562, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.26543388118516953, volume: 0.2345939933259177, height: 0.271995399654974}
- {id: 5, label: ARM_A, length: 0.15672874843560594, volume: 0.10589543937708568,
  height: 0.7562162162162162}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
