# `asmc lsp` checked by an independent client: pytest-lsp (pygls, with
# lsprotocol's types, which refuse a message that is not the protocol's):
# diagnostics, hover, definition, references, formatting, symbols, semantic
# tokens and completion.
#
#   python3 -m venv /tmp/venv && /tmp/venv/bin/pip install pytest-lsp
#   cargo build --release
#   /tmp/venv/bin/python -m pytest -q tools/lsp/test_session.py
import os
import pathlib

import pytest
import pytest_lsp
from lsprotocol import types
from pytest_lsp import ClientServerConfig, LanguageClient

ROOT = pathlib.Path(__file__).resolve().parents[2]
ASMC = os.environ.get("ASMC", str(ROOT / "target" / "release" / "asmc"))
SAMPLE = ROOT / "examples" / "sample4.asm"
URI = SAMPLE.as_uri()
TEXT = SAMPLE.read_text()


@pytest_lsp.fixture(config=ClientServerConfig(server_command=[ASMC, "lsp"]))
async def client(lsp_client: LanguageClient):
    await lsp_client.initialize_session(
        types.InitializeParams(capabilities=types.ClientCapabilities(), root_uri=ROOT.as_uri())
    )
    yield
    await lsp_client.shutdown_session()


def at(text, needle, skip=0):
    offset = text.index(needle) + skip
    line = text.count("\n", 0, offset)
    column = offset - (text.rfind("\n", 0, offset) + 1)
    return types.Position(line=line, character=column)


def open_doc(client, text, version):
    client.text_document_did_open(
        types.DidOpenTextDocumentParams(
            text_document=types.TextDocumentItem(uri=URI, language_id="asmc", version=version, text=text)
        )
    )


@pytest.mark.asyncio
async def test_diagnostics_hover_definition_formatting(client: LanguageClient):
    broken = TEXT.replace("pick P4", "pick P9", 1)
    open_doc(client, broken, 1)
    await client.wait_for_notification("textDocument/publishDiagnostics")
    diagnostics = client.diagnostics[URI]
    assert [d.code for d in diagnostics] == ["asmc::E0101"]
    assert diagnostics[0].range.start == at(broken, "P9")
    assert diagnostics[0].severity == types.DiagnosticSeverity.Error

    client.text_document_did_change(
        types.DidChangeTextDocumentParams(
            text_document=types.VersionedTextDocumentIdentifier(uri=URI, version=2),
            content_changes=[types.TextDocumentContentChangeWholeDocument(text=TEXT)],
        )
    )
    await client.wait_for_notification("textDocument/publishDiagnostics")
    assert list(client.diagnostics[URI]) == []

    doc = types.TextDocumentIdentifier(uri=URI)
    hover = await client.text_document_hover_async(
        types.HoverParams(text_document=doc, position=at(TEXT, "place P3", 6))
    )
    assert "part `P3`" in hover.contents.value
    assert "rests on P1, P2" in hover.contents.value

    definition = await client.text_document_definition_async(
        types.DefinitionParams(text_document=doc, position=at(TEXT, "place P3", 6))
    )
    assert definition.range.start.line == TEXT[: TEXT.index("part P3")].count("\n")

    references = await client.text_document_references_async(
        types.ReferenceParams(
            text_document=doc,
            position=at(TEXT, "place P3", 6),
            context=types.ReferenceContext(include_declaration=True),
        )
    )
    assert len(references) == 5

    edits = await client.text_document_formatting_async(
        types.DocumentFormattingParams(
            text_document=doc, options=types.FormattingOptions(tab_size=2, insert_spaces=True)
        )
    )
    assert list(edits) == []  # the example is canonical

    symbols = await client.text_document_document_symbol_async(types.DocumentSymbolParams(text_document=doc))
    assert [s.name for s in symbols][:4] == ["P1", "P2", "P3", "P4"]

    tokens = await client.text_document_semantic_tokens_full_async(
        types.SemanticTokensParams(text_document=doc)
    )
    assert len(tokens.data) % 5 == 0 and list(tokens.data[:2]) == [0, 0]

    completion = await client.text_document_completion_async(
        types.CompletionParams(text_document=doc, position=types.Position(line=0, character=0))
    )
    labels = {item.label for item in completion}
    assert {"place", "mesh", "P4", "mm"} <= labels
