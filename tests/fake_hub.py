# Copyright 2026 The lerobot_swarmbc authors. Licensed under the Apache License, Version 2.0.
"""A stand-in for the Hub's HTTP API, plugged in as huggingface_hub's transport: the real client runs unchanged."""

import base64
import json
import re

import httpx


class FakeHub:
    """Answers the endpoints `create_repo` and `upload_folder` use and keeps what a commit uploads."""

    def __init__(self):
        self.requests: list[tuple[str, str]] = []
        self.files: dict[str, dict[str, bytes]] = {}
        self.commit_messages: list[str] = []
        self.validated_cards: list[str] = []

    def __call__(self, request: httpx.Request) -> httpx.Response:
        path = request.url.path
        self.requests.append((request.method, path))
        if path == "/api/repos/create":
            body = json.loads(request.content)
            name = f"{body.get('organization') or 'user'}/{body['name']}" if "/" not in body["name"] else body["name"]
            return httpx.Response(200, json={"url": f"https://huggingface.co/{name}", "name": name})
        if path == "/api/validate-yaml":  # the client checks a README's metadata before committing it
            self.validated_cards.append(json.loads(request.content)["content"])
            return httpx.Response(200, json={"errors": [], "warnings": []})
        if "/tag/" in path or "/branch/" in path:  # LeRobot tags each dataset push with its codebase version
            return httpx.Response(200, json={})
        if "/preupload/" in path:
            files = json.loads(request.content)["files"]
            return httpx.Response(200, json={"files": [
                {"path": f["path"], "uploadMode": "regular", "shouldIgnore": False} for f in files]})
        if "/commit/" in path:
            repo = re.sub(r"^/api/(models|datasets)/", "", path).split("/commit/")[0]
            uploaded = self.files.setdefault(repo, {})
            for line in request.content.decode().splitlines():
                item = json.loads(line)
                if item["key"] == "header":
                    self.commit_messages.append(item["value"]["summary"])
                elif item["key"] == "file":
                    uploaded[item["value"]["path"]] = base64.b64decode(item["value"]["content"])
            return httpx.Response(200, json={"success": True, "commitOid": "0" * 40,
                                             "commitUrl": f"https://huggingface.co/{repo}/commit/{'0' * 40}"})
        return httpx.Response(404, json={"error": f"fake hub: no {request.method} {path}"})
