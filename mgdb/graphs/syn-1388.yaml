id: syn-1388
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.12862057131250393, volume: 0.09347707423580785,
  height: 0.573820395738204}
- {id: 1, label: BODY_LEGS, length: 0.14569051692309418, volume: 0.2898471615720524,
  height: 0.4865550481988838}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.23378144274432058, volume: 0.42180676855895194,
  height: 0.8079042670445601}
- {id: 3, label: LEG_A, length: 0.27235686714961843, volume: 0.10043668122270742,
  height: 0.16352739726027402}
- {id: 4, label: LEG_B, length: 0.2195506018704629, volume: 0.09443231441048035, height: 0.20547945205479448}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
