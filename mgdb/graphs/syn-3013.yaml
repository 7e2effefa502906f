id: syn-3013
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.22341787715611505, volume: 0.5269771991872977,
  height: 0.5108401084010841}
- {id: 1, label: ARM_B, length: 0.1957020859514434, volume: 0.11618631951237864, height: 0.8404706790123457}
- {id: 2, label: LEG_B, length: 0.1403728443890363, volume: 0.07208969824667018, height: 0.1254320987654321}
- {id: 3, label: HEAD, length: 0.10509654623440294, volume: 0.1240875912408759, height: 0.8996101364522419}
- {id: 4, label: LEG_A, length: 0.12208954347829908, volume: 0.06719843479569568,
  height: 0.13580246913580243}
- {id: 5, label: ARM_A, length: 0.21332110279070335, volume: 0.09346075701708179,
  height: 0.7672672672672673}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 5]
