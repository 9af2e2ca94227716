"""The out-of-line cffi interface in the cache (codegen/ffi.py): written once, read back without
cffi's parser, rewritten when damaged, parsed in line where the cache cannot be written."""

from powerbond.codegen import ffi as interfaces


def test_the_interface_is_written_once_and_declares_what_the_parser_declares(tmp_path):
    first = interfaces.interface(tmp_path)
    written = tmp_path / f"{interfaces.module_name()}.py"
    assert written.is_file()
    stamp = written.stat().st_mtime_ns
    second = interfaces.interface(tmp_path)
    assert written.stat().st_mtime_ns == stamp
    parsed = interfaces.parsed()
    for ffi in (first, second):
        assert ffi.sizeof("double") == parsed.sizeof("double") == 8
        assert ffi.typeof("double[]").cname == parsed.typeof("double[]").cname


def test_a_damaged_interface_is_written_anew(tmp_path):
    written = tmp_path / f"{interfaces.module_name()}.py"
    written.write_text("ffi = (\n", encoding="utf-8")   # a torn file: does not compile
    ffi = interfaces.interface(tmp_path)
    assert ffi.sizeof("int") == 4
    assert "_cffi_backend" in written.read_text(encoding="utf-8")


def test_a_directory_that_cannot_be_written_gets_the_interface_parsed_in_line(tmp_path):
    blocked = tmp_path / "a_file"          # a file where the cache directory should be
    blocked.write_text("", encoding="utf-8")
    ffi = interfaces.interface(blocked)
    assert ffi.sizeof("double") == 8
    assert sorted(path.name for path in tmp_path.iterdir()) == ["a_file"]


def test_writing_the_interface_prints_nothing(tmp_path, capfd):
    interfaces.interface(tmp_path)
    captured = capfd.readouterr()
    assert captured.out == "" and captured.err == ""
