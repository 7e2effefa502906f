id: syn-4316
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 240
nodes:
- {id: 0, label: LEG_A, length: 0.18625763529012446, volume: 0.087520884205115, height: 0.16245210727969348}
- {id: 1, label: ARM_A, length: 0.15292411807899178, volume: 0.11091119393394164,
  height: 0.7350724637681161}
- {id: 2, label: BODY_LEGS, length: 0.23158473990967315, volume: 0.5008353682046008,
  height: 0.5734680134680133}
- {id: 3, label: LEG_B, length: 0.1935325591617014, volume: 0.08777792057576146, height: 0.15283154121863798}
- {id: 4, label: ARM_B, length: 0.13074708200084656, volume: 0.08070942038298418,
  height: 0.752982456140351}
- {id: 5, label: HEAD, length: 0.10495386555866272, volume: 0.1322452126975967, height: 0.9057777777777778}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
