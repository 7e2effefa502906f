id: syn-4470
topology: ARM*2+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.11374310119271519, volume: 0.09738595592004098,
  height: 0.2898913951545531}
- {id: 1, label: LEG_A, length: 0.07129846298360816, volume: 0.03852725098240218,
  height: 0.09250398724082937}
- {id: 2, label: UNLABELED, length: 0.04713783573176345, volume: 0.003417051084913719,
  height: 0.21929824561403516}
- {id: 3, label: ARM_B, length: 0.1335579642000269, volume: 0.08038612677259523, height: 0.6502923976608187}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.1605946723612852, volume: 0.235007688364941,
  height: 0.8664717348927875}
- {id: 5, label: BODY_LEGS, length: 0.12209562312130882, volume: 0.3042029728344438,
  height: 0.5529970760233919}
- {id: 6, label: LEG_A, length: 0.2088607353244865, volume: 0.1358277806253203, height: 0.1946198830409357}
- {id: 7, label: ARM_A, length: 0.14271160508480574, volume: 0.10524517341534254,
  height: 0.6754385964912282}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
