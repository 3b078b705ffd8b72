"""ValidateScenario, Screen, health and reflection against a real daemon."""
import glob
import os

import grpc
import pytest
import yaml
from google.protobuf import json_format

from conftest import SOURCE_DIR
from landslide.v1 import scenario_pb2, service_pb2, service_pb2_grpc, validation_pb2


def load_scene(path):
    # The Python path to a Scenario is the same as the C++ one: YAML -> JSON mapping -> message.
    with open(path) as f:
        return json_format.ParseDict(yaml.safe_load(f), scenario_pb2.Scenario())


def stub(daemon):
    return service_pb2_grpc.LandslideServiceStub(daemon.channel)


def test_health_reports_serving(daemon):
    check = daemon.channel.unary_unary("/grpc.health.v1.Health/Check")
    # HealthCheckResponse{status: SERVING (1)} is field 1, varint 1.
    assert check(b"", timeout=10) == b"\x08\x01"


def test_reflection_lists_the_service(daemon):
    info = daemon.channel.stream_stream("/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo")
    # ServerReflectionRequest{list_services: ""} is field 7, length-delimited, empty.
    replies = list(info(iter([b"\x3a\x00"]), timeout=10))
    assert any(b"landslide.v1.LandslideService" in r for r in replies)


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(SOURCE_DIR, "scenes", "*.yaml"))),
                         ids=os.path.basename)
def test_bundled_scenes_validate(daemon, path):
    report = stub(daemon).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=load_scene(path)), timeout=30)
    assert report.valid, report
    assert report.estimate.total_particles > 0
    assert report.estimate.time_step > 0


def test_invalid_scene_names_its_field(daemon):
    scenario = load_scene(os.path.join(SOURCE_DIR, "scenes", "column_collapse_bui2008.yaml"))
    scenario.slides[0].drucker_prager.friction_deg = 75
    scenario.run.end_time = float("nan")
    report = stub(daemon).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=scenario), timeout=30)
    assert not report.valid
    paths = [i.field_path for i in report.issues if i.severity == validation_pb2.SEVERITY_ERROR]
    assert "slides[0].drucker_prager.friction_deg" in paths
    assert "run.end_time" in paths


def test_server_limit_applies(start_daemon):
    d = start_daemon("--max-particles", "1000")
    scenario = load_scene(os.path.join(SOURCE_DIR, "scenes", "dam_break_buchner.yaml"))
    report = stub(d).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=scenario), timeout=30)
    assert not report.valid
    assert report.issues[0].field_path == "resolution.dx"


def test_screen_matches_the_formula(daemon):
    r = stub(daemon).Screen(service_pb2.ScreenRequest(
        slide_speed=5.0, slide_thickness=0.15, slide_volume=0.06, slide_density=1620, water_depth=0.3,
        slope_angle_deg=45, channel_width=0.5, porosity=0.39, distances=[1.0, 3.0]), timeout=10)
    m = 1620 * 0.06 / (1000 * 0.5 * 0.09)
    f = 5.0 / (9.81 * 0.3) ** 0.5
    import math
    p = f * 0.5 ** 0.5 * m ** 0.25 * math.cos(6 / 7 * math.radians(45)) ** 0.5
    assert r.impulse_product == pytest.approx(p, rel=1e-12)
    assert r.max_amplitude == pytest.approx(0.3 * 4 / 9 * p ** 0.8, rel=1e-12)
    assert r.inside_validity
    assert not r.at_distances[0].beyond_peak and r.at_distances[1].beyond_peak


def test_screen_rejects_bad_input_by_field(daemon):
    with pytest.raises(grpc.RpcError) as e:
        stub(daemon).Screen(service_pb2.ScreenRequest(slide_speed=-1, slide_thickness=0.1, slide_volume=0.1,
                                                      water_depth=0.3, slope_angle_deg=45), timeout=10)
    assert e.value.code() == grpc.StatusCode.INVALID_ARGUMENT
    assert "slide_speed" in e.value.details()


def test_oversized_message_is_refused_and_daemon_carries_on(start_daemon):
    d = start_daemon("--max-message-bytes", "4096")
    scenario = load_scene(os.path.join(SOURCE_DIR, "scenes", "hydrostatic_tank.yaml"))
    scenario.description = "x" * 8192
    with pytest.raises(grpc.RpcError) as e:
        stub(d).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=scenario), timeout=10)
    assert e.value.code() == grpc.StatusCode.RESOURCE_EXHAUSTED
    scenario.description = "fits"
    assert stub(d).ValidateScenario(service_pb2.ValidateScenarioRequest(scenario=scenario), timeout=10).valid
